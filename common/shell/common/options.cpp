#include "shell/common/options.h"

#include "core/base/error.h"
#include "core/io/text_parse.h"
#include "core/io/utf8.h"

#include <cctype>
#include <filesystem>

namespace rad {

namespace {

ShellOptions parseOptions(int argc, char** argv, bool offscreen) {
    ShellOptions o;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw InputError(a + " needs a value");
            return argv[++i];
        };
        if (a == "--help" || a == "-h") {
            o.help = true;
        } else if (a == "--out" && offscreen) {
            o.out = value();
            // The image is PNG bytes: a name that says another format (x.jpg) is refused
            std::string ext = std::filesystem::path(o.out).extension().string();
            for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
            if (!ext.empty() && ext != ".png")
                throw InputError("--out '" + quotableUtf8(o.out) + "': the image is written as " +
                                 "PNG; give a name ending in .png, not " + quotableUtf8(ext));
        } else if ((a == "--layout" || a == "--values") && offscreen) {
            // Given, a report is written: an empty name is a mistake, not "no report"
            (a == "--layout" ? o.layout : o.values) = value();
            if (argv[i][0] == '\0') throw InputError(a + " '': an empty file name");
        } else if (a == "--live" && offscreen) {
            o.live = true;
        } else if (a == "--check-keys" && offscreen) {
            o.checkKeys = true;
        } else if (a == "--size") {
            ImageSize s = parseImageSize(value(), "--size", 16384);
            o.width = s.width, o.height = s.height;
        } else if (a == "--keys") {
            o.keys = value();
        } else if (a == "--lang") {
            std::string l = value();
            if (l != "fr" && l != "en")
                throw InputError("--lang '" + quotableUtf8(l) + "': expected fr or en");
            o.language = l == "fr" ? Language::fr : Language::en;
        } else if (a == "--fullscreen" && !offscreen) {
            o.fullscreen = true;
        } else if (a == "--quit-after-frames" && !offscreen) {
            o.quitAfterFrames = int(parseInteger(value(), "--quit-after-frames", 1, 1000000));
        } else {
            throw InputError("unknown option '" + quotableUtf8(a) + "'");
        }
    }
    if (offscreen && !o.help && !o.checkKeys && o.out.empty())
        throw InputError("--out FILE.png is required");
    return o;
}

} // namespace

ShellOptions parseShellOptions(int argc, char** argv, bool offscreen) {
    try {
        return parseOptions(argc, argv, offscreen);
    } catch (const InputError& e) {
        // The value parsers quote what was typed: print it as valid UTF-8
        throw InputError(sanitizeUtf8(e.what()));
    }
}

std::string shellUsage(const std::string& program, bool offscreen) {
    if (offscreen)
        return "usage: " + program +
               "-offscreen --out FILE.png [--size WxH] [--keys \"KEYS\"] [--lang fr|en] "
               "[--layout FILE] [--values FILE] [--live] [--check-keys]\n"
               "  s (screenshot) and f (full screen) do nothing offscreen: the image is --out";
    return "usage: " + program + " [--size WxH] [--fullscreen] [--keys \"KEYS\"] [--lang fr|en]";
}

std::string programName(const char* argv0) {
    std::string name = std::filesystem::path(argv0 ? argv0 : "demo").filename().string();
    const std::string suffix = "-offscreen";
    if (name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
        name.resize(name.size() - suffix.size());
    return name;
}

} // namespace rad
