// libFuzzer target: arbitrary bytes as a board's replies to GalilTcpBoard (the client side of
// the DMC link: response framing, number lists, the data record, the TC fetch after a '?').
// A loopback listener stands in for the board; per input the board reconnects, and a thread
// answers each request line (up to its CR) with the next chunk of the input (chunks split by
// 0xFF), then half-closes. Any crash, sanitizer report (e.g. a reply number too large
// for its integer) or a record that breaks its invariants is a finding.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <thread>
#include <vector>

#include "tactus/board/galil_tcp_board.h"

namespace {

using namespace tactus::board;

int g_listener = -1;
GalilTcpBoard* g_board = nullptr;

void Check(bool ok) {
  if (!ok) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  g_listener = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  Check(::bind(g_listener, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
  Check(::listen(g_listener, 4) == 0);
  Check(::getsockname(g_listener, reinterpret_cast<sockaddr*>(&a), &len) == 0);
  GalilTcpConfig config;
  config.port = ntohs(a.sin_port);
  config.reply_timeout = std::chrono::milliseconds(2);  // a short reply waits this long
  g_board = new GalilTcpBoard(config);  // connects: the first accept is below
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > 4096) return 0;  // a reply stream fits the socket buffer
  static bool first = true;
  if (!first) Check(g_board->Reconnect().ok());
  first = false;
  const int peer = ::accept4(g_listener, nullptr, nullptr, SOCK_CLOEXEC);
  Check(peer >= 0);
  std::vector<std::pair<const std::uint8_t*, std::size_t>> chunks;
  for (std::size_t start = 1, i = 1; i <= size; ++i) {
    if (i == size || data[i] == 0xFF) {
      chunks.emplace_back(data + start, i - start);
      start = i + 1;
    }
  }
  std::thread board([&] {
    for (const auto& [bytes, n] : chunks) {
      char c = 0;  // one request line, then its reply
      while (::recv(peer, &c, 1, 0) == 1 && c != '\r') {
      }
      if (c != '\r') break;
      if (n > 0 && ::send(peer, bytes, n, MSG_NOSIGNAL) != static_cast<ssize_t>(n)) break;
    }
    ::shutdown(peer, SHUT_WR);  // then EOF: no call waits for its timeout
  });
  BoardResult r = BoardResult::Ok();
  switch (data[0] % 5) {
    case 0: {
      DataRecord record{};
      r = g_board->ReadRecord(record);
      if (r.ok())
        for (const AxisRecord& axis : record.axes) Check(axis.switches <= 255);
      break;
    }
    case 1: {
      PerAxis<double> values{};
      r = g_board->GetParameter(AxisParameter::kSpeed, values);
      break;
    }
    case 2: {
      std::int32_t us = 0;
      r = g_board->GetSampleTime(us);
      break;
    }
    case 3: {
      int exponent = 0;
      r = g_board->GetContourTime(exponent);
      break;
    }
    default:
      r = g_board->ServoHere(AxisSet::All());
      break;
  }
  Check(r.ok() || r.status != BoardStatus::kOk);
  ::shutdown(peer, SHUT_RD);  // wakes the thread if the board stopped asking
  board.join();
  ::close(peer);
  return 0;
}
