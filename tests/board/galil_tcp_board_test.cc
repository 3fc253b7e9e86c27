#include "tactus/board/galil_tcp_board.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "raw_client.h"

#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "server_harness.h"
#include "tactus/core/error.h"

namespace tactus::board {
namespace {

using namespace std::chrono_literals;
using testing::ServerHarness;

GalilTcpConfig Config(std::uint16_t port, std::chrono::milliseconds reply_timeout = 2000ms) {
  GalilTcpConfig c;
  c.port = port;
  c.reply_timeout = reply_timeout;
  return c;
}

PerAxis<std::int32_t> Inc(std::int32_t a, std::int32_t b) { return {a, b, 0, 0, 0, 0, 0, 0}; }

using testing::RawClient;

DataRecord Read(MotionBoard& b) {
  DataRecord r;
  const BoardResult res = b.ReadRecord(r);
  EXPECT_TRUE(res.ok()) << BoardStatusText(res.status);
  return r;
}

TEST(GalilTcpBoardTest, PreloadedContourGivesTheSameEncoderLogAsInProcess) {
  // The same calls on an in-process board and over TCP, then the same
  // stepping: the per-sample encoder logs must be identical.
  auto drive = [](MotionBoard& b) {
    ASSERT_TRUE(b.ContourMode(AxisSet(0b11)).ok());
    ASSERT_TRUE(b.SetContourTime(-1).ok());
    for (int i = 0; i < 40; ++i)
      ASSERT_TRUE(b.ContourData(Inc(37 * (i % 7) - 90, 500 - 25 * i)).ok());
    ASSERT_TRUE(b.ContourData(Inc(3, -3), 1).ok());
    ASSERT_TRUE(b.EndContour().ok());
    ASSERT_TRUE(b.SetContourTime(3).ok());
  };
  constexpr int kSamples = 40 * 8 + 2 + 5;
  auto log_of = [](FakeBoard& board) {
    std::vector<std::pair<std::int32_t, std::int32_t>> log;
    for (int s = 0; s < kSamples; ++s) {
      board.Step();
      DataRecord r;
      board.ReadRecord(r);
      log.emplace_back(r.axes[0].position_counts, r.axes[1].position_counts);
    }
    return log;
  };

  FakeBoard local;
  drive(local);
  const auto expected = log_of(local);

  ServerHarness h(/*free_running=*/false);
  GalilTcpBoard tcp(Config(h.port()));
  drive(tcp);
  std::vector<std::pair<std::int32_t, std::int32_t>> got;
  h.Run([&](FakeBoard& board, DmcServer&) { got = log_of(board); });
  EXPECT_EQ(got, expected);
  const DataRecord r = Read(tcp);
  EXPECT_EQ(r.contour_state, ContourState::kOff);
  EXPECT_FALSE(r.contour_underrun);
  EXPECT_EQ(r.axes[0].position_counts, expected.back().first);
  EXPECT_EQ(r.sample_counter, static_cast<std::uint32_t>(kSamples));
}

TEST(GalilTcpBoardTest, DataRecordCarriesEveryFieldOverTheWire) {
  ServerHarness h(false);
  GalilTcpBoard tcp(Config(h.port()));
  PerAxis<std::int32_t> targets{100, -200, 300, -400, 500, -600, 700, -800};
  ASSERT_TRUE(tcp.PositionAbsolute(AxisSet::All(), targets).ok());
  ASSERT_TRUE(tcp.Begin(AxisSet::None()).ok());
  ASSERT_TRUE(tcp.MotorOff(AxisSet::Of(Axis::kH)).ok());
  DataRecord direct;
  h.Run([&](FakeBoard& b, DmcServer&) {
    for (int c = 0; c < kAnalogCount; ++c) b.SetAnalogInput(c, -9.5 + 2.7 * c);
    b.InjectPositionError(Axis::kC, 7);
    b.Step(5);  // mid-move: torques and errors are non-zero
    b.ReadRecord(direct);
  });
  const DataRecord r = Read(tcp);
  EXPECT_EQ(r.sample_counter, direct.sample_counter);
  for (int i = 0; i < kAxisCount; ++i) {
    const auto& a = r.axes[static_cast<std::size_t>(i)];
    const auto& d = direct.axes[static_cast<std::size_t>(i)];
    EXPECT_EQ(a.position_counts, d.position_counts) << i;
    EXPECT_EQ(a.position_error_counts, d.position_error_counts) << i;
    EXPECT_NEAR(a.torque_v, d.torque_v, 5e-5) << i;
    EXPECT_EQ(a.switches, d.switches) << i;
    EXPECT_EQ(a.stop_code, d.stop_code) << i;
  }
  EXPECT_EQ(r.analog_counts, direct.analog_counts);  // 4 decimals of volts recover 16-bit counts
  EXPECT_EQ(r.contour_buffer_space, direct.contour_buffer_space);
  EXPECT_TRUE(r.axes[7].motor_off());
  EXPECT_TRUE(r.axes[0].in_motion());
}

// An underrun leaves the board's _TC at 42 until TC reads it: the next contour must not be
// reported dry at its first record. (Found by the soak: after one real underrun, every motion
// on that board failed at once, "ran dry", until the daemon was restarted.)
TEST(GalilTcpBoardTest, AContourAfterAnUnderrunIsNotReportedDry) {
  ServerHarness h(false);
  GalilTcpBoard tcp(Config(h.port()));
  for (int contour = 0; contour < 3; ++contour) {
    ASSERT_TRUE(tcp.ContourMode(AxisSet::Of(Axis::kA)).ok());
    EXPECT_FALSE(Read(tcp).contour_underrun) << contour;
    ASSERT_TRUE(tcp.SetContourTime(1).ok());
    ASSERT_TRUE(tcp.ContourData(Inc(2, 0)).ok());
    h.Run([](FakeBoard& b, DmcServer&) { b.Step(5); });  // 2 samples of data, then dry
    EXPECT_TRUE(Read(tcp).contour_underrun) << contour;
    ASSERT_TRUE(tcp.EndContour().ok());
    h.Run([](FakeBoard& b, DmcServer&) { b.Step(1); });
  }
}

TEST(GalilTcpBoardTest, RejectionsComeBackWithTheBoardsCode) {
  ServerHarness h(false);
  GalilTcpBoard tcp(Config(h.port()));
  ASSERT_TRUE(tcp.MotorOff(AxisSet::Of(Axis::kA)).ok());
  EXPECT_EQ(tcp.Begin(AxisSet::Of(Axis::kA)), BoardResult::Rejected(TcCode::kBeginMotorOff));
  EXPECT_EQ(tcp.ContourData(Inc(1, 1)), BoardResult::Rejected(TcCode::kContourRecordRange));
  PerAxis<double> kp{};
  kp[1] = 2000.0;
  EXPECT_EQ(tcp.SetParameter(AxisParameter::kProportionalGain, AxisSet::Of(Axis::kB), kp),
            BoardResult::Rejected(TcCode::kNumberOutOfRange));
  EXPECT_EQ(tcp.SetSampleTime(1), BoardResult::Rejected(TcCode::kNumberOutOfRange));
  // The link survives rejections.
  kp[1] = 10.5;
  ASSERT_TRUE(tcp.SetParameter(AxisParameter::kProportionalGain, AxisSet::Of(Axis::kB), kp).ok());
  PerAxis<double> back{};
  ASSERT_TRUE(tcp.GetParameter(AxisParameter::kProportionalGain, back).ok());
  EXPECT_EQ(back[1], 10.5);
  EXPECT_EQ(back[0], 6.0);
  ASSERT_TRUE(tcp.SetSampleTime(500).ok());
  std::int32_t tm = 0;
  ASSERT_TRUE(tcp.GetSampleTime(tm).ok());
  EXPECT_EQ(tm, 500);
  int dt = 0;
  ASSERT_TRUE(tcp.SetContourTime(-1).ok());
  ASSERT_TRUE(tcp.GetContourTime(dt).ok());
  EXPECT_EQ(dt, -1);
  EXPECT_TRUE(tcp.connected());
}

TEST(GalilTcpBoardTest, BadInputIsAnsweredAndOtherClientsKeepBeingServed) {
  ServerHarness h(false);
  RawClient raw(h.port());
  GalilTcpBoard good(Config(h.port()));
  struct Row {
    std::string bytes;
    const char* tc;  // what "TC" reports afterwards
  };
  const Row rows[] = {
      {"XY\r", " 1"},
      {"PA 12abc\r", " 4"},
      {"PA 99999999999999999999\r", " 4"},
      {"KP 1e3\r", " 4"},
      {std::string(5000, 'A') + "\r", " 5"},
      {"\x80\x81\xfe\xff\r", " 97"},
      {std::string("BG\0A", 4) + "\r", " 1"},
      {"MG \"hi\"\r", " 4"},
      {"CD 1,2\r", " 41"},
  };
  for (const Row& row : rows) {
    EXPECT_EQ(raw.Ask(row.bytes, 1), "?") << row.bytes.substr(0, 20);
    EXPECT_EQ(raw.Ask("TC\r", 1), std::string(row.tc) + "\r\n:") << row.bytes.substr(0, 20);
    Read(good);  // the other client is still served between the bad lines
  }
  // Still a working connection, and the seed's own forms work on it.
  EXPECT_EQ(raw.Ask("CM ABCDEFGH;\r", 1), ":");
  EXPECT_EQ(raw.Ask("DT 8;\r", 1), ":");
  EXPECT_EQ(raw.Ask("CD 1,2,3,4,5,6,7,8; WC;\r", 2), "::");
  EXPECT_EQ(raw.Ask("DT0;\r", 1), ":");
  EXPECT_EQ(raw.Ask("CD0;\r", 1), ":");
  EXPECT_EQ(raw.Ask("TP A\r\n", 1), " 0\r\n:");  // CR LF counts once
}

TEST(GalilTcpBoardTest, AVanishingStreamerLeavesItsAxesStoppedOnThePath) {
  ServerHarness h(/*free_running=*/true);
  {
    GalilTcpBoard streamer(Config(h.port()));
    ASSERT_TRUE(streamer.ContourMode(AxisSet(0b11)).ok());
    ASSERT_TRUE(streamer.SetContourTime(4).ok());  // 16 samples per segment
    for (int i = 0; i < 200; ++i) ASSERT_TRUE(streamer.ContourData(Inc(16, -16)).ok());
    std::this_thread::sleep_for(150ms);
    ASSERT_EQ(Read(streamer).contour_state, ContourState::kRunning);
  }  // the streamer's socket closes mid-contour
  GalilTcpBoard observer(Config(h.port()));
  DataRecord r;
  const auto deadline = std::chrono::steady_clock::now() + 3s;
  do {
    r = Read(observer);
  } while (r.contour_state != ContourState::kOff && std::chrono::steady_clock::now() < deadline);
  ASSERT_EQ(r.contour_state, ContourState::kOff);
  EXPECT_EQ(r.axes[0].stop_code, StopCode::kStopCommand);
  EXPECT_GT(r.axes[0].position_counts, 0);
  EXPECT_LT(r.axes[0].position_counts, 200 * 16);                    // stopped well before the end
  EXPECT_EQ(r.axes[1].position_counts, -r.axes[0].position_counts);  // on the path: no jump
  std::this_thread::sleep_for(100ms);
  const DataRecord later = Read(observer);
  EXPECT_EQ(later.axes[0].position_counts, r.axes[0].position_counts);
  EXPECT_GT(later.sample_counter, r.sample_counter);  // the board kept running, the axes held
}

TEST(GalilTcpBoardTest, AStalledBoardTimesOutThenReconnects) {
  ServerHarness h(false);
  GalilTcpBoard tcp(Config(h.port(), 100ms));
  ASSERT_TRUE(Read(tcp).sample_counter == 0);
  h.StallAsync(400ms);
  DataRecord r;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(tcp.ReadRecord(r).status, BoardStatus::kTimeout);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 350ms);  // bounded by the reply timeout
  EXPECT_FALSE(tcp.connected());
  EXPECT_EQ(tcp.Begin(AxisSet::None()).status, BoardStatus::kDisconnected);
  h.Run([](FakeBoard&, DmcServer&) {});  // the stall is over
  ASSERT_TRUE(tcp.Reconnect().ok());
  EXPECT_TRUE(tcp.ReadRecord(r).ok());
}

TEST(GalilTcpBoardTest, ConnectFailureNamesTheAddress) {
  std::uint16_t unused = 0;
  {
    ServerHarness h(false);
    unused = h.port();
  }  // now nobody listens there
  try {
    GalilTcpBoard tcp(Config(unused));
    FAIL() << "connected to a closed port";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(unused)), std::string::npos)
        << e.what();
  }
  GalilTcpConfig bad = Config(1);
  bad.host = "galil.example";
  EXPECT_THROW(GalilTcpBoard{bad}, Error);
}

TEST(GalilTcpBoardTest, ServerRefusesClientsBeyondItsLimit) {
  DmcServerConfig config;
  config.max_clients = 1;
  DmcServer server(config);
  FakeBoard board;
  std::atomic<bool> stop{false};
  std::thread t([&] {
    while (!stop) server.Poll(board, 1ms);
  });
  {
    GalilTcpBoard first(Config(server.port()));
    EXPECT_TRUE(Read(first).contour_buffer_space == kContourBufferSegments);
    GalilTcpBoard second(Config(server.port(), 200ms));  // TCP connects, then the server closes it
    DataRecord r;
    EXPECT_NE(second.ReadRecord(r).status, BoardStatus::kOk);
    EXPECT_TRUE(first.ReadRecord(r).ok());
  }
  stop = true;
  t.join();
}

// Issue: tactus-galil-sim accepted 8 idle connections and then locked out every new
// client, tactusd included.
TEST(GalilTcpBoardTest, IdleConnectionsNeverLockOutAWorkingClient) {
  DmcServerConfig config;
  config.max_clients = 2;
  config.idle_timeout = 400ms;
  config.min_idle_to_replace = 100ms;
  DmcServer server(config);
  FakeBoard board;
  std::atomic<bool> stop{false};
  std::thread t([&] {
    while (!stop) server.Poll(board, 1ms);
  });
  {
    RawClient idle1(server.port()), idle2(server.port());  // connect, then say nothing
    std::this_thread::sleep_for(200ms);
    // Full, but both have been silent past min_idle_to_replace: a newcomer is served.
    GalilTcpBoard worker(Config(server.port()));
    DataRecord r;
    EXPECT_TRUE(worker.ReadRecord(r).ok());
    // The working client keeps talking and is never closed; the other silent one is,
    // after the idle timeout.
    for (int k = 0; k < 12; ++k) {
      std::this_thread::sleep_for(50ms);
      EXPECT_TRUE(worker.ReadRecord(r).ok()) << k;
    }
    stop = true;
    t.join();
    EXPECT_EQ(server.client_count(), 1u);
    EXPECT_EQ(server.idle_closes(), 2u);  // one to make room, one for the timeout
  }
}

}  // namespace
}  // namespace tactus::board
