// The encoding helper: the well-formed sequences of the Unicode standard (chapter 3, table 3-7)
// pass, everything else is found and replaced by U+FFFD one byte at a time.
#include "core/io/utf8.h"

#include <gtest/gtest.h>

using namespace rad;

TEST(Utf8, WellFormedSequencesPass) {
    for (const char* s : {"", "plain", "caf\xC3\xA9", "\xE2\x82\xAC", "\xF0\x9F\x98\x80",
                          "\xED\x9F\xBF", "\xF4\x8F\xBF\xBF"})
        EXPECT_TRUE(validUtf8(s)) << s;
}

TEST(Utf8, IllFormedSequencesAreFoundAndReplaced) {
    // Latin-1, a lone lead byte, an overlong '/', a surrogate, above U+10FFFF, a lone trail.
    for (const char* s :
         {"caf\xE9", "\xC3", "\xC0\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80", "\x80"})
        EXPECT_FALSE(validUtf8(s)) << s;
    EXPECT_EQ(invalidUtf8At("caf\xE9!"), 3u);
    EXPECT_EQ(sanitizeUtf8("caf\xE9!"), "caf\xEF\xBF\xBD!");
    EXPECT_EQ(sanitizeUtf8("\xC3\xA9\xC3"), "\xC3\xA9\xEF\xBF\xBD");
    EXPECT_TRUE(validUtf8(sanitizeUtf8("\xFF\xFE\xC0\xAF\xED\xA0\x80")));
}
