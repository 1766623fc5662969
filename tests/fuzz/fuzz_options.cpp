// Fuzzes the option-value parsers (vectors "x,y,z", sizes "WxH", whole numbers, numbers):
// each line of the input is given to each parser. Only a value or an InputError may come back.
#include "core/base/error.h"
#include "core/io/text_parse.h"

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    for (std::string line; std::getline(in, line);) {
        try {
            (void)rad::parseVector3(line, "--eye");
        } catch (const rad::InputError&) {
        }
        try {
            (void)rad::parseImageSize(line, "--size", 16384);
        } catch (const rad::InputError&) {
        }
        try {
            (void)rad::parseInteger(line, "--hemicube", 2, 4096);
        } catch (const rad::InputError&) {
        }
        try {
            (void)rad::parseNumber(line, "--tolerance");
        } catch (const rad::InputError&) {
        }
    }
    return 0;
}
