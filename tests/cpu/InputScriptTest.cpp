// Input scripts (InputScript): the existing format reads as before, a mouse-tilt event sets the
// mouse tilt, a pen event's own tilt makes it a tablet's, bad values are refused naming the event
// and the field; and the stroke sample each pen event adds carries the mouse tilt or its own.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "InputScript.h"
#include "StrokeCapture.h"

namespace hs::app {
namespace {

namespace fs = std::filesystem;

class InputScriptTest : public ::testing::Test {
protected:
  InputScriptTest() { fs::create_directories(mDir); }
  ~InputScriptTest() override { fs::remove_all(mDir); }

  fs::path write(const std::string& json) const {
    const fs::path path = mDir / "script.json";
    std::ofstream(path) << json;
    return path;
  }
  // The message loading `json` fails with, or "" when it loads.
  std::string refusal(const std::string& json) const {
    try {
      loadScript(write(json));
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }

  fs::path mDir = fs::temp_directory_path() /
                  ("hs-script-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
};

TEST_F(InputScriptTest, TheExistingFormatReadsAsBefore) {
  const RecordedScript s = loadScript(write(R"({"events": [
    {"frame": 2, "type": "down", "x": 342, "y": 134, "pressure": 0.6},
    {"frame": 3, "type": "move", "x": 372, "y": 159},
    {"frame": 4, "type": "up", "x": 392, "y": 189},
    {"frame": 8, "type": "key", "key": "ctrl+z"},
    {"frame": 9, "type": "zoom", "amount": -2},
    {"frame": 10, "type": "quit"}]})"));
  ASSERT_EQ(s.events.size(), 6u);
  EXPECT_EQ(s.events[0].first, 2u);
  EXPECT_EQ(s.events[0].second.kind, InputEvent::Kind::Down);
  EXPECT_EQ(s.events[0].second.position, glm::vec2(342, 134));
  EXPECT_FLOAT_EQ(s.events[0].second.pressure, 0.6f);
  EXPECT_FLOAT_EQ(s.events[1].second.pressure, 0.5f);
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(s.events[i].second.tilt) << "event " << i << " is the mouse's";
  EXPECT_EQ(s.events[3].second.text, "ctrl+z");
  EXPECT_EQ(s.events[4].second.amount, -2.0f);
  EXPECT_EQ(s.events[5].second.kind, InputEvent::Kind::Quit);
}

TEST_F(InputScriptTest, MouseTiltAndTabletTilt) {
  const RecordedScript s = loadScript(write(R"({"events": [
    {"frame": 1, "type": "mouse-tilt", "degrees": 35},
    {"frame": 2, "type": "down", "x": 10, "y": 20},
    {"frame": 3, "type": "move", "x": 12, "y": 20, "tiltX": -20, "tiltY": 45},
    {"frame": 4, "type": "up", "x": 14, "y": 20, "tiltY": 10}]})"));
  ASSERT_EQ(s.events.size(), 4u);
  EXPECT_EQ(s.events[0].second.kind, InputEvent::Kind::MouseTilt);
  EXPECT_EQ(s.events[0].second.amount, 35.0f);
  EXPECT_FALSE(s.events[1].second.tilt);
  ASSERT_TRUE(s.events[2].second.tilt);
  EXPECT_EQ(*s.events[2].second.tilt, glm::vec2(-20, 45));
  ASSERT_TRUE(s.events[3].second.tilt);
  EXPECT_EQ(*s.events[3].second.tilt, glm::vec2(0, 10)) << "a tablet's tiltX not given is 0";
}

TEST_F(InputScriptTest, BadValuesAreRefusedNamingTheField) {
  const auto expectRefused = [&](const std::string& events, const std::string& message) {
    const std::string got = refusal(R"({"events": [)" + events + "]}");
    EXPECT_NE(got.find(message), std::string::npos) << "got \"" << got << "\", expected \"" << message << "\"";
  };
  expectRefused(R"({"type": "quit"}, {"type": "mouse-tilt", "degrees": 120})",
                "script.json: events[1].degrees: expected a number in [0,90], got 120");
  expectRefused(R"({"type": "mouse-tilt", "degrees": -5})", "events[0].degrees: expected a number in [0,90], got -5");
  expectRefused(R"({"type": "mouse-tilt"})", "events[0].degrees: expected the mouse tilt in degrees");
  expectRefused(R"({"type": "mouse-tilt", "degrees": "steep"})",
                "events[0].degrees: expected a number in [0,90], got \"steep\"");
  // JSON has no NaN or infinity: the reader refuses them as it parses, naming the file.
  expectRefused(R"({"type": "mouse-tilt", "degrees": NaN})", "script.json: not JSON");
  expectRefused(R"({"type": "mouse-tilt", "degrees": 1e999})", "script.json: not JSON");
  expectRefused(R"({"type": "down", "x": 1, "y": 1, "tiltX": 95})",
                "events[0].tiltX: expected a number in [-90,90], got 95");
  expectRefused(R"({"type": "move", "x": 1, "y": 1, "tiltY": null})", "events[0].tiltY: expected a number in [-90,90]");
  expectRefused(R"({"type": "down", "x": 1, "y": 1, "pressure": 2})",
                "events[0].pressure: expected a number in [0,1], got 2");
  expectRefused(R"({"type": "down", "x": "left", "y": 1})", "events[0].x: expected a number");
  expectRefused(R"({"type": "tilt", "degrees": 10})", "events[0].type: expected down, move, up");
  EXPECT_EQ(refusal(R"({"events": [{"type": "mouse-tilt", "degrees": 90}, {"type": "mouse-tilt", "degrees": 0}]})"), "")
      << "the ends of the range are taken";
}

TEST_F(InputScriptTest, PenSamplesCarryTheMouseTiltOrTheirOwn) {
  input::MousePen mouse;
  InputEvent down;
  down.kind = InputEvent::Kind::Down;
  down.position = {100, 80};
  down.pressure = 0.7f;
  compute::StrokeSample s = strokeSample(down, mouse, 0.25);
  EXPECT_EQ(s.screen, glm::vec2(100, 80));
  EXPECT_EQ(s.pressure, 0.7f);
  EXPECT_EQ(s.tiltX, 0.0f) << "the mouse upright";
  EXPECT_EQ(s.tiltY, 0.0f);
  EXPECT_EQ(s.time, 0.25);
  mouse.wheelTilt(8); // Ctrl+wheel, 8 notches: 40 degrees
  s = strokeSample(down, mouse, 0.3);
  EXPECT_FLOAT_EQ(s.tiltX, 40.0f);
  EXPECT_EQ(s.tiltY, 0.0f);
  EXPECT_NEAR(compute::StrokeCapture::tiltMagnitudeDegrees(s), 40.0f, 1e-4f) << "the angle capture reads";
  // A tablet's event keeps its own tilt whatever the mouse's, clamped to the format's range.
  InputEvent pen = down;
  pen.tilt = glm::vec2(-12.0f, 200.0f);
  s = strokeSample(pen, mouse, 0.3);
  EXPECT_EQ(s.tiltX, -12.0f);
  EXPECT_EQ(s.tiltY, 90.0f);
}

TEST_F(InputScriptTest, EveryMalformedShapeIsNamed) {
  const std::string path = (mDir / "script.json").string();
  EXPECT_EQ(refusal("[]"), path + ": expected an object {\"events\": [...]}, got []");
  EXPECT_EQ(refusal("{}"), path + ": events: expected an array of events, got nothing");
  EXPECT_EQ(refusal(R"({"events": {"type": "quit"}})"), path + ": events: expected an array of events, got {\"type\":\"quit\"}");
  EXPECT_EQ(refusal(R"({"events": [3]})"), path + ": events[0]: expected an event object, got 3");
  EXPECT_EQ(refusal(R"({"events": [{"type": 3}]})"), path + ": events[0].type: expected a string, got 3");
  EXPECT_EQ(refusal(R"({"events": [{"type": "key", "key": ["z"]}]})"),
            path + ": events[0].key: expected a string, got [\"z\"]");
  EXPECT_EQ(refusal(R"({"events": [{"type": "quit", "frame": -1}]})"),
            path + ": events[0].frame: expected an integer in [0, 9223372036854775807], got -1");
  EXPECT_EQ(refusal(R"({"events": [{"type": "quit", "frame": 1.5}]})"),
            path + ": events[0].frame: expected an integer in [0, 9223372036854775807], got 1.5");
  EXPECT_EQ(refusal(R"({"events": [{"type": "resize", "width": "800", "height": 600}]})"),
            path + ": events[0].width: expected an integer in [16, 8192], got \"800\"");
  EXPECT_EQ(refusal(R"({"events": [{"type": "resize", "width": 800, "height": 9000}]})"),
            path + ": events[0].height: expected an integer in [16, 8192], got 9000");
  EXPECT_EQ(refusal(R"({"events": [{"type": "resize", "width": 800}]})"),
            path + ": events[0]: expected width and height from 16 to 8192 pixels");
  EXPECT_EQ(refusal(R"({"events": [{"type": "move", "x": 1e300}]})"), path + ": events[0].x: expected a number, got 1e+300");
}

TEST_F(InputScriptTest, DeepNestingIsRefusedBeforeParsing) {
  const std::string deep = R"({"events": [)" + std::string(100000, '[') + std::string(100000, ']') + "]}";
  EXPECT_EQ(refusal(deep), (mDir / "script.json").string() +
                               ": byte 74: JSON nested deeper than 64 levels of arrays and objects (hairsketch reads at most 64)");
  EXPECT_EQ(parseScript(R"({"events": [{"type": "quit", "name": "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[["}]})",
                        "inline")
                .events.size(),
            1u)
      << "brackets inside strings do not nest";
}

} // namespace
} // namespace hs::app
