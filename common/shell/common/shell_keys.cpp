// The shell's key table and what its keys do: the dispatch of a key to the shell or the demo,
// the check that a demo takes none of the shell's keys, the help's shared entries and the key
// test (Shell::checkKeys).
#include "shell/common/key_string.h"
#include "shell/common/shell.h"

#include <algorithm>
#include <iterator>
#include <stdexcept>

namespace rad {

namespace {

// The shell's keys, declared once: the dispatch (Shell::key), the help and the collision check
// with a demo's keys (the Shell's constructor) all read this table.
enum class SharedKey {
    help,
    reset,
    screenshot,
    fullScreen,
    courseStep,
    language,
    textSize,
    stop,
    quit,
    mouse
};
struct SharedKeyEntry {
    const char* keys; // shell/common/key_string.h: declaredKeyCodes
    SharedKey what;
    const char *fr, *en;
};
const SharedKeyEntry sharedKeyTable[] = {
    {"r", SharedKey::reset, "revenir au début", "reset"},
    {"n p", SharedKey::courseStep, "étape suivante / précédente du cours",
     "next / previous course step"},
    {"s", SharedKey::screenshot, "capture d’écran (PNG)", "screenshot (PNG)"},
    {"f", SharedKey::fullScreen, "plein écran", "full screen"},
    {"l", SharedKey::language, "English", "français"},
    {"*", SharedKey::textSize, "texte plus grand (×1,25 jusqu’à ×2, puis ×1)",
     "larger text (×1.25 up to ×2, then ×1)"},
    {"h", SharedKey::help, "afficher / masquer l’aide", "show / hide this help"},
    {"<esc>", SharedKey::stop, "arrêter le calcul en cours (sans calcul : quitter)",
     "stop the work under way (none: quit)"},
    {"q", SharedKey::quit, "quitter", "quit"},
    {"<drag>", SharedKey::mouse, "tourner autour de la scène", "orbit the scene"},
    {"<wheel>", SharedKey::mouse, "rapprocher / éloigner", "zoom in / out"},
};

// Esc after the work ended stops nothing and does not quit for this long (seconds): a stop
// pressed as the work ends is not taken for a quit.
constexpr double stopGrace = 2;

} // namespace

void Shell::declareDemoKeys() {
    // The demo's keys, and none of them the shell's
    for (const KeyHelp& k : demo_->keys())
        for (int code : declaredKeyCodes(k.keys)) {
            for (const SharedKeyEntry& e : sharedKeyTable)
                for (int taken : declaredKeyCodes(e.keys))
                    if (taken == code)
                        throw std::logic_error(
                            program_ + ": the demo declares '" + keyName(code, false) + "' (" +
                            k.en + "), a key of the shell (" + e.en + "): choose another key");
            demoKeys_.push_back(code);
        }
}

std::vector<KeyHelp> Shell::sharedKeys() const {
    std::vector<KeyHelp> out;
    for (const SharedKeyEntry& e : sharedKeyTable) out.push_back({e.keys, e.fr, e.en});
    return out;
}

std::string Shell::checkKeys() {
    std::string out;
    int checked = 0;
    const auto scan = [&](const std::string& what) {
        const Language shown = language_;
        for (Language l : {Language::fr, Language::en}) {
            language_ = l;
            Overlay o;
            demo_->overlay(*this, o);
            for (const Overlay::Line& line : o.lines)
                for (const char* bad : {"NaN", "∞"}) // as App::number writes them
                    if (line.text.find(bad) != std::string::npos) {
                        out += "nan " + what + ": " + line.text + "\n";
                        break;
                    }
        }
        language_ = shown;
    };
    for (const KeyHelp& k : demo_->keys())
        for (int code : declaredKeyCodes(k.keys)) {
            const std::string name =
                declaredKeyNames(k.keys, false) + " (" + keyName(code, false) + ")";
            demo_->reset(*this);
            const int presses = code == ' ' ? 3 : 10;
            for (int n = 1; n <= presses; ++n) {
                key(code);
                ++checked;
                if (keyUnused_) {
                    out += "dead " + name + " at press " + std::to_string(n) + "\n";
                    break;
                }
                scan(name + " ×" + std::to_string(n));
            }
        }
    demo_->reset(*this);
    // The help as it shows in each language: one line per entry, its keys' names then its text
    std::vector<KeyHelp> all = demo_->keys(), shared = sharedKeys();
    all.insert(all.end(), shared.begin(), shared.end());
    for (const KeyHelp& k : all) {
        out += "help-fr " + declaredKeyNames(k.keys, true) + " — " + k.fr + "\n";
        out += "help-en " + declaredKeyNames(k.keys, false) + " — " + k.en + "\n";
    }
    return out + "keys-checked " + std::to_string(checked) + "\n";
}

ShellAction Shell::key(int k) {
    keyUnused_ = false;
    for (size_t e = 0; e < std::size(sharedKeyTable); ++e)
        for (int code : declaredKeyCodes(sharedKeyTable[e].keys))
            if (code == k) return shared(int(e), k);
    // The demo sees only the keys it declares; space is its step()
    if (std::find(demoKeys_.begin(), demoKeys_.end(), k) == demoKeys_.end())
        keyUnused_ = true;
    else if (k == ' ')
        demo_->step(*this);
    else
        keyUnused_ = !demo_->key(*this, k);
    return ShellAction::none;
}

ShellAction Shell::shared(int index, int k) {
    switch (sharedKeyTable[size_t(index)].what) {
    case SharedKey::help:
        help_ = !help_;
        break;
    case SharedKey::reset:
        demo_->reset(*this);
        break;
    case SharedKey::screenshot:
        return ShellAction::screenshot;
    case SharedKey::fullScreen:
        return ShellAction::fullScreen;
    case SharedKey::courseStep:
        return k == 'n' ? ShellAction::nextStep : ShellAction::previousStep;
    case SharedKey::language:
        language_ = language_ == Language::fr ? Language::en : Language::fr;
        break;
    case SharedKey::textSize:
        textScale_ = textScale_ >= 2 ? 1 : std::min(2.0, textScale_ * 1.25);
        break;
    case SharedKey::stop:
        if (demo_->cancel(*this)) break; // long work stopped, not the program
        // Pressed as the work ended (a stop meant): say so rather than quit
        if (now() - lastWork_ < stopGrace) {
            message(tr("Le calcul était déjà fini : Échap n’a rien arrêté (q pour quitter).",
                       "The work had already ended: Esc stopped nothing (q quits)."));
            break;
        }
        return ShellAction::quit;
    case SharedKey::quit:
        return ShellAction::quit;
    case SharedKey::mouse:
        keyUnused_ = true;
        break;
    }
    return ShellAction::none;
}

} // namespace rad
