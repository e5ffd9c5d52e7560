// The test-case helper itself: TestCase::set must fail loudly on a key or file that is not there, in the plain
// runners (stability, validation, accuracy) as in these tests, instead of running the case with the tutorial's
// value.
#include "TestCase.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

using namespace sluice;

TEST(TestCase, SetReplacesATopLevelKey) {
    cases::TestCase c("hydrostaticTank2D", "setKey");
    c.set("system/controlDict", "endTime", "3");
    std::ifstream in(c.dir() / "system/controlDict");
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_NE(text.str().find("\nendTime: 3\n"), std::string::npos) << text.str();
}

TEST(TestCase, SetThrowsOnAMissingKeyOrFile) {
    cases::TestCase c("hydrostaticTank2D", "setMissing");
    try {
        c.set("system/controlDict", "endTme", "3");
        ADD_FAILURE() << "a missing key did not throw";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("'endTme' in system/controlDict"), std::string::npos) << e.what();
    }
    EXPECT_THROW(c.set("system/noSuchDict", "endTime", "3"), std::runtime_error);
}
