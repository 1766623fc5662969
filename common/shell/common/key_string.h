// The --keys string, read whole before any key runs: characters are keys (one UTF-8 character
// each, never one byte); <left> <right> <up> <down> <pgup> <pgdn> <esc> <space> <enter> name the
// others;
// <orbit:dx,dy> is a left drag of dx, dy pixels, <zoom:n> n wheel clicks, <click:x,y> a left
// click at a pixel (whole numbers, nothing after them). A token that is none of these is refused
// with its position and a short excerpt around it (keyStringError).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace rad {

// One event of a --keys string.
struct KeyEvent {
    enum class Kind { key, orbit, zoom, click };
    Kind kind = Kind::key;
    int key = 0;        // the key code (shell/common/demo.h), or -1: a character no demo uses
    int x = 0, y = 0;   // orbit: the drag; zoom: x wheel clicks; click: the pixel
    std::size_t at = 0; // where it starts: byte offset in the string
    std::string shown;  // as a message names it: "+", "<left>", "é", "\xC3"
};

// The events in order; throws InputError (keyStringError) at the first token that is not one.
std::vector<KeyEvent> parseKeyString(const std::string& keys);

// "--keys, character N (…excerpt…): why" — N counted in characters from 1, the excerpt a few
// characters either side of byte `at`, valid UTF-8 whatever the string holds.
std::string keyStringError(const std::string& keys, std::size_t at, const std::string& why);

// The keys of one help line as a demo or the shell declares them (KeyHelp::keys): tokens of the
// --keys syntax separated by single spaces ("+ -", "<left> <right>", "u <space>"), and <click>
// (a left click, no key) or <drag> / <wheel> (the mouse). The one declaration the help, the key
// dispatch and the collision check all read. Throws std::logic_error on a token that is none
// (a programming error, caught by every test that starts the demo).
std::vector<int> declaredKeyCodes(const std::string& declaration);
// The declaration as the help shows it: "← →", "+ / -", "u / espace" (French) or "u / space".
std::string declaredKeyNames(const std::string& declaration, bool french);
// One key's name in the help: "a", "←", "espace" / "space", "Échap" / "Esc", "Entrée" / "Enter".
std::string keyName(int code, bool french);

} // namespace rad
