// App::tr (shell/common/demo.h) picks the text of the current language and returns a copy, so
// that a text built in the call (a temporary) outlives it. Under AddressSanitizer
// (scripts/test-asan) a reference into the temporary would be reported as a use after its scope.
#include "shell/common/demo.h"

#include <gtest/gtest.h>

#include <string>
#include <type_traits>

namespace {
class TestApp : public rad::App {
  public:
    explicit TestApp(rad::Language l) { language_ = l; }
};
} // namespace

TEST(AppText, TrPicksTheLanguageAndReturnsACopy) {
    static_assert(
        std::is_same_v<decltype(std::declval<const rad::App&>().tr("", "")), std::string>);
    TestApp fr(rad::Language::fr), en(rad::Language::en);
    const std::string& a = fr.tr(std::string("Étape ") + "9", std::string("Step ") + "9");
    const std::string& b = en.tr(std::string("Étape ") + "9", std::string("Step ") + "9");
    EXPECT_EQ(a, "Étape 9");
    EXPECT_EQ(b, "Step 9");
}
