#include <gtest/gtest.h>

#include <limits>

#include "core/json_writer.h"

using namespace tribbles;

TEST(JsonWriter, WritesNestedValues) {
    JsonWriter j;
    j.begin_object();
    j.value("frames", 30).value("name", "a\"b\n").value("ok", true);
    j.begin_array("size").value("", 320).value("", 180).end_array();
    j.begin_object("empty").end_object();
    j.end_object();
    EXPECT_EQ(j.str(), "{\n  \"frames\": 30,\n  \"name\": \"a\\\"b\\n\",\n  \"ok\": true,\n  \"size\": [320, 180],\n"
                       "  \"empty\": {}\n}\n");
}

TEST(JsonWriter, NonFiniteNumbersBecomeNull) {
    JsonWriter j;
    j.begin_object().value("x", std::numeric_limits<double>::quiet_NaN()).end_object();
    EXPECT_NE(j.str().find("\"x\": null"), std::string::npos);
}

TEST(JsonWriter, EscapesControlCharacters) { EXPECT_EQ(json_escape(std::string("\x01", 1)), "\"\\u0001\""); }
