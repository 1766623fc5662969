#include "core/scene/large_scenes.h"

#include "core/base/error.h"

#include <charconv>

namespace rad {

std::optional<Scene> largeSceneArgument(const std::string& arg) {
    const auto colon = arg.find(':');
    const std::string name = arg.substr(0, colon);
    int defaultSize = 0, maxSize = 0;
    Scene (*make)(int) = nullptr;
    if (name == "cathedral")
        defaultSize = cathedralDefaultBays, maxSize = cathedralMaxBays, make = cathedral;
    else if (name == "factory")
        defaultSize = factoryDefaultSpans, maxSize = factoryMaxSpans, make = factory;
    else
        return std::nullopt;
    int size = defaultSize;
    if (colon != std::string::npos) {
        const std::string text = arg.substr(colon + 1);
        auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), size);
        if (text.empty() || ec != std::errc() || end != text.data() + text.size() || size < 1 ||
            size > maxSize)
            throw InputError(arg + ": the size after '" + name +
                             ":' must be a whole number from 1 to " + std::to_string(maxSize) +
                             " (" + (name == "cathedral" ? "bays" : "spans") + ")");
    }
    return make(size);
}

} // namespace rad
