#include "tactus/board/dmc_server.h"

#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <array>
#include <cerrno>

#include "socket_util.h"

namespace tactus::board {
namespace {

// A client that sends more than this without a line being executable
// (e.g. while its WC waits) is flooding; it is disconnected.
constexpr std::size_t kMaxPendingInput = 1 << 20;

}  // namespace

struct DmcServer::Session {
  std::uint32_t id = 0;
  UniqueFd fd;
  DmcLineFramer framer;
  std::string inbox;
  std::size_t inbox_pos = 0;
  std::string outbox;
  std::size_t outbox_pos = 0;
  bool have_line = false;  // `line` is being executed (a WC is waiting)
  std::string line;
  std::size_t offset = 0;
  DmcWaitState wait;
  bool peer_closed = false;
  std::chrono::steady_clock::time_point heard;  // connected, or last bytes received
};

DmcServer::DmcServer(const DmcServerConfig& config) : config_(config) {
  listener_ = detail::ListenTcp(config.bind_address, config.port, port_);
}

DmcServer::~DmcServer() = default;

void DmcServer::Accept(MotionBoard& board) {
  while (true) {
    const int fd = ::accept4(listener_.get(), nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) return;  // EAGAIN, or a transient accept error: try next poll
    UniqueFd owned(fd);
    const auto now = std::chrono::steady_clock::now();
    if (sessions_.size() >= config_.max_clients) {
      // Full: the newcomer takes the place of the client silent longest, if it has
      // been silent long enough; otherwise it is refused (closed by UniqueFd).
      std::size_t oldest = sessions_.size();
      for (std::size_t i = 0; i < sessions_.size(); ++i)
        if (!sessions_[i]->have_line &&
            (oldest == sessions_.size() || sessions_[i]->heard < sessions_[oldest]->heard))
          oldest = i;
      if (oldest == sessions_.size() || config_.idle_timeout.count() == 0 ||
          now - sessions_[oldest]->heard < config_.min_idle_to_replace) {
        ++disconnects_;
        continue;
      }
      Close(oldest, board);
      ++idle_closes_;
    }
    detail::SetNoDelay(fd);
    auto s = std::make_unique<Session>();
    s->id = next_session_id_++;
    s->fd = std::move(owned);
    s->heard = now;
    sessions_.push_back(std::move(s));
  }
}

bool DmcServer::Serve(Session& s, MotionBoard& board) {
  DmcReplyWriter reply;
  while (true) {
    if (s.have_line) {
      reply.Clear();
      const std::uint32_t epoch = interpreter_.contour_epoch();
      const DmcLineStatus st = interpreter_.ExecuteLine(board, s.line, s.offset, s.wait, reply);
      if (interpreter_.contour_epoch() != epoch) contour_owner_ = s.id;
      s.outbox.append(reply.view());
      if (st == DmcLineStatus::kWaiting) break;
      s.have_line = false;
    }
    if (s.outbox.size() - s.outbox_pos > config_.max_pending_output) return false;
    if (s.inbox_pos >= s.inbox.size()) break;
    const DmcLineFramer::Event ev = s.framer.Push(s.inbox[s.inbox_pos++]);
    if (ev.kind == DmcLineFramer::Kind::kLine) {
      s.line.assign(ev.line);
      s.offset = 0;
      s.wait = {};
      s.have_line = true;
    } else if (ev.kind == DmcLineFramer::Kind::kRejected) {
      reply.Clear();
      interpreter_.Reject(ev.code, reply);
      s.outbox.append(reply.view());
    }
  }
  s.inbox.erase(0, s.inbox_pos);
  s.inbox_pos = 0;
  return s.inbox.size() <= kMaxPendingInput;
}

bool DmcServer::Flush(Session& s) {
  while (s.outbox_pos < s.outbox.size()) {
    const ssize_t n = ::send(s.fd.get(), s.outbox.data() + s.outbox_pos,
                             s.outbox.size() - s.outbox_pos, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n > 0) {
      s.outbox_pos += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) break;
    return false;
  }
  if (s.outbox_pos == s.outbox.size()) {
    s.outbox.clear();
    s.outbox_pos = 0;
  }
  return s.outbox.size() - s.outbox_pos <= config_.max_pending_output;
}

void DmcServer::Close(std::size_t index, MotionBoard& board) {
  Session& s = *sessions_[index];
  if (contour_owner_ == s.id) {
    // The streamer is gone: never leave its contour axes to run dry on
    // their own; halt them where they are now.
    DataRecord rec;
    if (board.ReadRecord(rec).ok() && rec.contour_state != ContourState::kOff)
      board.Stop(interpreter_.contour_axes());
    contour_owner_ = 0;
  }
  sessions_.erase(sessions_.begin() + static_cast<std::ptrdiff_t>(index));
  ++disconnects_;
}

void DmcServer::Poll(MotionBoard& board, std::chrono::milliseconds timeout) {
  std::vector<pollfd> fds;
  fds.reserve(sessions_.size() + 1);
  fds.push_back({listener_.get(), POLLIN, 0});
  bool any_waiting = false;
  for (const auto& s : sessions_) {
    short events = POLLIN;
    if (s->outbox_pos < s->outbox.size()) events |= POLLOUT;
    fds.push_back({s->fd.get(), events, 0});
    any_waiting = any_waiting || s->have_line;
  }
  // A waiting WC depends on the board, not on the socket: look again soon.
  const auto wait_ms = any_waiting ? std::min<std::int64_t>(timeout.count(), 1) : timeout.count();
  const int n =
      ::poll(fds.data(), fds.size(), static_cast<int>(std::max<std::int64_t>(wait_ms, 0)));
  if (n < 0 && errno != EINTR) return;

  // Serve in order; iterate by id so that closing one does not skip another.
  const std::size_t polled = fds.size() - 1;
  std::size_t i = 0;
  for (std::size_t k = 0; k < polled && i < sessions_.size(); ++k) {
    Session& s = *sessions_[i];
    const short rev = fds[k + 1].revents;
    if (rev & (POLLIN | POLLHUP | POLLERR)) {
      std::array<char, 4096> buf;
      while (true) {
        const ssize_t got = ::recv(s.fd.get(), buf.data(), buf.size(), MSG_DONTWAIT);
        if (got > 0) {
          s.heard = std::chrono::steady_clock::now();
          s.inbox.append(buf.data(), static_cast<std::size_t>(got));
          if (s.inbox.size() > kMaxPendingInput) break;
          continue;
        }
        if (got == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR))
          s.peer_closed = true;
        break;
      }
    }
    bool keep = Serve(s, board);
    keep = Flush(s) && keep;
    const bool silent = config_.idle_timeout.count() > 0 && !s.have_line &&
                        std::chrono::steady_clock::now() - s.heard > config_.idle_timeout;
    if (!keep || s.peer_closed || silent) {
      if (silent && keep && !s.peer_closed) ++idle_closes_;
      Close(i, board);
      continue;
    }
    ++i;
  }
  // Accepted after serving (a full table may close a silent session for a newcomer);
  // new sessions are served from the next call on.
  if (fds[0].revents & POLLIN) Accept(board);
}

}  // namespace tactus::board
