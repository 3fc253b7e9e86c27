#include "tactus/comms/command_codec.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "tactus/comms/wire.h"

namespace tactus::comms {
namespace {

using control::CommandKind;
using control::RejectCode;

tactus_lcm::command_t Base(CommandKind kind) {
  tactus_lcm::command_t w{};
  w.client_id = 42;
  w.seq = 1;
  w.kind = static_cast<std::int8_t>(kind);
  w.finger_mask = 0x0F;
  w.vector[2] = 1.0;
  w.angle = 0.5;
  w.max_step = 0.2;
  w.bracket_iterations = 3;
  w.h_cutoff = 1e-8;
  w.finger_model = 2;
  SetText(w.name, "slip.tolerance");
  w.value = 0.001;
  return w;
}

struct Case {
  const char* name;
  CommandKind kind;
  void (*edit)(tactus_lcm::command_t&);
  RejectCode expected;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

const Case kCases[] = {
    {"valid_rotate", CommandKind::kRotate, [](tactus_lcm::command_t&) {}, RejectCode::kNone},
    {"valid_move", CommandKind::kMove, [](tactus_lcm::command_t&) {}, RejectCode::kNone},
    {"valid_estop", CommandKind::kEStop, [](tactus_lcm::command_t&) {}, RejectCode::kNone},
    {"valid_set_parameter", CommandKind::kSetParameter, [](tactus_lcm::command_t&) {},
     RejectCode::kNone},
    {"valid_switch_face", CommandKind::kSwitchFace,
     [](tactus_lcm::command_t& w) {
       w.finger_mask = 0x04;
       w.value = 5;
       w.vector[2] = 0.0;  // no brackets
     },
     RejectCode::kNone},
    {"valid_switch_face_with_brackets", CommandKind::kSwitchFace,
     [](tactus_lcm::command_t& w) {
       w.finger_mask = 0x04;
       w.value = 5;
       w.vector[1] = 0.00635;  // 0.25 in along y
       w.vector[2] = 0.0;
     },
     RejectCode::kNone},
    {"switch_face_bracket_too_long", CommandKind::kSwitchFace,
     [](tactus_lcm::command_t& w) {
       w.finger_mask = 0x04;
       w.value = 5;
       w.vector[2] = 0.03;  // over the 1 in limit
     },
     RejectCode::kOutOfRange},
    {"switch_face_bracket_nan", CommandKind::kSwitchFace,
     [](tactus_lcm::command_t& w) {
       w.finger_mask = 0x04;
       w.value = 5;
       w.vector[0] = std::nan("");
     },
     RejectCode::kNotFinite},
    {"switch_face_two_fingers", CommandKind::kSwitchFace,
     [](tactus_lcm::command_t& w) {
       w.finger_mask = 0x06;
       w.value = 5;
     },
     RejectCode::kOutOfRange},
    {"switch_face_no_face", CommandKind::kSwitchFace,
     [](tactus_lcm::command_t& w) {
       w.finger_mask = 0x04;
       w.value = 7;
     },
     RejectCode::kOutOfRange},
    {"switch_face_fractional_face", CommandKind::kSwitchFace,
     [](tactus_lcm::command_t& w) {
       w.finger_mask = 0x04;
       w.value = 4.5;
     },
     RejectCode::kOutOfRange},
    {"switch_face_nan", CommandKind::kSwitchFace,
     [](tactus_lcm::command_t& w) {
       w.finger_mask = 0x04;
       w.value = std::nan("");
     },
     RejectCode::kNotFinite},
    {"client_zero", CommandKind::kHold, [](tactus_lcm::command_t& w) { w.client_id = 0; },
     RejectCode::kBadClient},
    {"unknown_kind", CommandKind::kHold, [](tactus_lcm::command_t& w) { w.kind = 99; },
     RejectCode::kUnknownKind},
    {"negative_kind", CommandKind::kHold, [](tactus_lcm::command_t& w) { w.kind = -3; },
     RejectCode::kUnknownKind},
    {"move_nan", CommandKind::kMove,
     [](tactus_lcm::command_t& w) { w.joints[2][4] = std::nan(""); }, RejectCode::kNotFinite},
    {"move_inf", CommandKind::kMove, [](tactus_lcm::command_t& w) { w.joints[0][0] = INFINITY; },
     RejectCode::kNotFinite},
    {"move_beyond_range", CommandKind::kMove,
     [](tactus_lcm::command_t& w) { w.joints[1][1] = 9.0; }, RejectCode::kOutOfRange},
    {"move_no_finger", CommandKind::kMove, [](tactus_lcm::command_t& w) { w.finger_mask = 0x30; },
     RejectCode::kOutOfRange},
    {"rotate_zero_axis", CommandKind::kRotate, [](tactus_lcm::command_t& w) { w.vector[2] = 0.0; },
     RejectCode::kBadAxis},
    {"rotate_nan_axis", CommandKind::kRotate,
     [](tactus_lcm::command_t& w) { w.vector[0] = std::nan(""); }, RejectCode::kNotFinite},
    {"rotate_nan_angle", CommandKind::kRotate,
     [](tactus_lcm::command_t& w) { w.angle = std::nan(""); }, RejectCode::kNotFinite},
    {"rotate_huge_angle", CommandKind::kRotate, [](tactus_lcm::command_t& w) { w.angle = 100.0; },
     RejectCode::kOutOfRange},
    // 0: the daemon's configured step, not a refusal.
    {"rotate_default_step", CommandKind::kRotate,
     [](tactus_lcm::command_t& w) { w.max_step = 0.0; }, RejectCode::kNone},
    {"rotate_negative_step", CommandKind::kRotate,
     [](tactus_lcm::command_t& w) { w.max_step = -0.1; }, RejectCode::kOutOfRange},
    {"rotate_bad_iterations", CommandKind::kRotate,
     [](tactus_lcm::command_t& w) { w.bracket_iterations = -1; }, RejectCode::kOutOfRange},
    {"rotate_bad_cutoff", CommandKind::kRotate, [](tactus_lcm::command_t& w) { w.h_cutoff = 2.0; },
     RejectCode::kOutOfRange},
    {"rotate_bad_model", CommandKind::kRotate, [](tactus_lcm::command_t& w) { w.finger_model = 7; },
     RejectCode::kOutOfRange},
    {"translate_too_far", CommandKind::kTranslate,
     [](tactus_lcm::command_t& w) { w.vector[0] = 1.0; }, RejectCode::kOutOfRange},
    {"translate_nan", CommandKind::kTranslate,
     [](tactus_lcm::command_t& w) { w.vector[1] = std::nan(""); }, RejectCode::kNotFinite},
    {"parameter_empty", CommandKind::kSetParameter,
     [](tactus_lcm::command_t& w) { SetText(w.name, ""); }, RejectCode::kOutOfRange},
    {"parameter_bad_char", CommandKind::kSetParameter,
     [](tactus_lcm::command_t& w) { SetText(w.name, "a;b"); }, RejectCode::kOutOfRange},
    {"parameter_nan", CommandKind::kSetParameter,
     [](tactus_lcm::command_t& w) { w.value = std::nan(""); }, RejectCode::kNotFinite},
};

class CheckCommandTest : public ::testing::TestWithParam<Case> {};

TEST_P(CheckCommandTest, AcceptsOrRejectsWithTheRightCode) {
  const Case& c = GetParam();
  tactus_lcm::command_t w = Base(c.kind);
  c.edit(w);
  control::Command out;
  out.kind = CommandKind::kNone;
  const Verdict v = CheckCommand(w, CommandLimits{}, &out);
  EXPECT_EQ(v.code, c.expected) << v.reason.data();
  if (c.expected == RejectCode::kNone) {
    EXPECT_EQ(out.kind, c.kind);
  } else {
    EXPECT_EQ(out.kind, CommandKind::kNone);  // nothing written on rejection
    EXPECT_GT(std::string(v.reason.data()).size(), 5u);
  }
}

INSTANTIATE_TEST_SUITE_P(CommandCodecTest, CheckCommandTest, ::testing::ValuesIn(kCases),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(CommandCodecTest, RotateAxisIsNormalisedAndRoundTrips) {
  tactus_lcm::command_t w = Base(CommandKind::kRotate);
  w.vector[0] = -1;
  w.vector[1] = 1;
  w.vector[2] = 1;
  control::Command c;
  ASSERT_TRUE(CheckCommand(w, {}, &c).ok());
  EXPECT_NEAR(c.rotate.axis_unit.norm(), 1.0, 1e-15);
  const tactus_lcm::command_t back = ToWire(c, 0);
  control::Command again;
  ASSERT_TRUE(CheckCommand(back, {}, &again).ok());
  EXPECT_TRUE(again.rotate.axis_unit.isApprox(c.rotate.axis_unit));
  EXPECT_EQ(again.rotate.bracket_iterations, 3);
}

// A switch-face's face and brackets survive the wire both ways.
TEST(CommandCodecTest, SwitchFaceBracketRoundTrips) {
  tactus_lcm::command_t w = Base(CommandKind::kSwitchFace);
  w.finger_mask = 0x04;
  w.value = 5;
  w.vector[0] = 0.0;
  w.vector[1] = 0.00635;
  w.vector[2] = 0.0;
  control::Command c;
  ASSERT_TRUE(CheckCommand(w, {}, &c).ok());
  EXPECT_EQ(c.to_face, 5);
  EXPECT_EQ(c.displacement_m, Vector3(0.0, 0.00635, 0.0));
  control::Command again;
  ASSERT_TRUE(CheckCommand(ToWire(c, 0), {}, &again).ok());
  EXPECT_EQ(again.to_face, 5);
  EXPECT_EQ(again.displacement_m, c.displacement_m);
}

// Found by the command fuzzer: a finite but huge axis overflowed norm() and
// was accepted as a zero axis.
TEST(CommandCodecTest, AHugeFiniteAxisNormalisesToAUnitAxis) {
  tactus_lcm::command_t w = Base(CommandKind::kRotate);
  w.vector[0] = 1e300;
  w.vector[1] = -1e300;
  w.vector[2] = 0.0;
  control::Command c;
  ASSERT_TRUE(CheckCommand(w, {}, &c).ok());
  EXPECT_NEAR(c.rotate.axis_unit.norm(), 1.0, 1e-12);
  EXPECT_NEAR(c.rotate.axis_unit.x(), std::sqrt(0.5), 1e-12);
}

TEST(SequenceTrackerTest, RejectsDuplicatesAndOldNumbersPerClient) {
  SequenceTracker t;
  EXPECT_EQ(t.Check(1, 5, 0.0), RejectCode::kNone);
  EXPECT_EQ(t.Check(1, 5, 0.1), RejectCode::kDuplicate);
  EXPECT_EQ(t.Check(1, 4, 0.2), RejectCode::kOutOfOrder);
  EXPECT_EQ(t.Check(2, 1, 0.3), RejectCode::kNone);  // another client has its own numbers
  EXPECT_EQ(t.Check(1, 6, 0.4), RejectCode::kNone);
  EXPECT_EQ(t.Check(0, 1, 0.5), RejectCode::kBadClient);
}

// The 33rd client used to be refused for good (and with it `reset`): a full table
// now hands the place of the client heard from longest ago to the new one.
TEST(SequenceTrackerTest, AFullTableServesANewClientInThePlaceOfTheOldest) {
  SequenceTracker t(/*forget_after_s=*/1000.0);
  for (int i = 1; i <= SequenceTracker::kMaxClients; ++i)
    ASSERT_EQ(t.Check(i, 1, 0.1 * i), RejectCode::kNone);
  EXPECT_EQ(t.size(), SequenceTracker::kMaxClients);
  EXPECT_EQ(t.Check(1, 2, 10.0), RejectCode::kNone);  // client 1 speaks again: 2 is now the oldest
  EXPECT_EQ(t.Check(999, 1, 11.0), RejectCode::kNone);
  EXPECT_EQ(t.size(), SequenceTracker::kMaxClients);
  EXPECT_EQ(t.displaced(), 1);
  EXPECT_EQ(t.Check(1, 2, 12.0), RejectCode::kDuplicate);  // 1 is still known
  EXPECT_EQ(t.Check(2, 1, 13.0), RejectCode::kNone);       // 2 was forgotten: a new client
  // Hundreds of one-shot clients (a `tactus send` per call) never lock anyone out.
  for (int i = 0; i < 500; ++i) ASSERT_EQ(t.Check(10000 + i, 1, 20.0 + i), RejectCode::kNone);
  EXPECT_EQ(t.size(), SequenceTracker::kMaxClients);
}

TEST(SequenceTrackerTest, TheLeaseHolderIsNeverForgotten) {
  SequenceTracker t(/*forget_after_s=*/5.0);
  ASSERT_EQ(t.Check(7, 100, 0.0), RejectCode::kNone);  // the lease holder, heard first
  for (int i = 0; i < 3 * SequenceTracker::kMaxClients; ++i)
    ASSERT_EQ(t.Check(1000 + i, 1, 1.0 + 0.01 * i, /*keep_id=*/7), RejectCode::kNone);
  // Long silent and the oldest, yet kept: a replay of its last command is still refused.
  EXPECT_EQ(t.Check(7, 100, 60.0, 7), RejectCode::kDuplicate);
  EXPECT_EQ(t.Check(7, 101, 60.1, 7), RejectCode::kNone);
}

TEST(SequenceTrackerTest, ASilentClientIsForgottenAfterTheConfiguredTime) {
  SequenceTracker t(/*forget_after_s=*/5.0);
  ASSERT_EQ(t.Check(1, 10, 0.0), RejectCode::kNone);
  ASSERT_EQ(t.Check(2, 10, 4.0), RejectCode::kNone);
  EXPECT_EQ(t.Check(1, 10, 4.9), RejectCode::kDuplicate);  // heard at 4.9 now
  ASSERT_EQ(t.Check(3, 1, 9.5), RejectCode::kNone);         // 2 silent 5.5 s: forgotten
  EXPECT_EQ(t.size(), 2);
  EXPECT_EQ(t.forgotten(), 1);
  EXPECT_EQ(t.displaced(), 0);
  EXPECT_EQ(t.Check(2, 1, 9.6), RejectCode::kNone);  // back as a new client, any number
}

TEST(CommandCodecTest, AckCarriesTheVerdict) {
  Verdict v;
  v.code = RejectCode::kBadAxis;
  std::snprintf(v.reason.data(), v.reason.size(), "axis length 0 is zero");
  const auto ack = MakeAck(42, 9, 6, v, 123);
  EXPECT_FALSE(ack.accepted);
  EXPECT_EQ(ack.code, static_cast<std::int16_t>(RejectCode::kBadAxis));
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(ack.reason)), "axis length 0 is zero");
}

}  // namespace
}  // namespace tactus::comms
