#include "tactus/control/async_board.h"

#include <algorithm>
#include <chrono>
#include <thread>

namespace tactus::control {

using board::BoardResult;
using board::BoardStatus;

AsyncBoard::AsyncBoard(board::MotionBoard* inner) : inner_(inner) {}

AsyncBoard::~AsyncBoard() { Stop(); }

BoardResult AsyncBoard::Start() {
  Observed first;
  BoardResult result = inner_->ReadRecord(first.record);
  if (!result.ok()) return result;
  record_.Publish(first);
  last_ = first;
  inner_->GetSampleTime(sample_time_us_);
  inner_->GetContourTime(contour_time_);
  stop_.store(false);
  thread_ = std::thread([this] { Loop(); });
  return BoardResult::Ok();
}

void AsyncBoard::Stop() {
  if (!thread_.joinable()) return;
  stop_.store(true, std::memory_order_release);
  thread_.join();
}

namespace {

// Statuses that mean the link itself is gone, not a command the board refused.
bool LinkFailure(BoardStatus s) {
  return s == BoardStatus::kTimeout || s == BoardStatus::kDisconnected ||
         s == BoardStatus::kProtocolError;
}

constexpr std::chrono::milliseconds kFirstBackoff{50}, kMaxBackoff{2000};

}  // namespace

void AsyncBoard::LinkLost(BoardStatus why) {
  faulted_.store(true, std::memory_order_release);
  link_error_.store(static_cast<std::uint8_t>(why), std::memory_order_release);
  link_.store(static_cast<std::uint8_t>(Link::kDown), std::memory_order_release);
  backoff_ = kFirstBackoff;
  next_try_ = std::chrono::steady_clock::now() + backoff_;
}

// The board's state after a drop is unknown (a DMC runs its contour buffer dry on its
// own): stop every axis first, then read it, and only then say the link is back.
void AsyncBoard::TryReconnect() {
  const auto now = std::chrono::steady_clock::now();
  if (now < next_try_) {
    std::this_thread::sleep_for(std::min<std::chrono::steady_clock::duration>(
        next_try_ - now, std::chrono::milliseconds(10)));
    return;
  }
  Observed seen = Counted();
  const bool back = inner_->Reconnect().ok() && inner_->Stop(board::AxisSet::All()).ok() &&
                    (!pending_abort_ || inner_->Abort().ok()) &&
                    (pending_motor_off_.Empty() || inner_->MotorOff(pending_motor_off_).ok()) &&
                    inner_->ReadRecord(seen.record).ok();
  if (back) {
    pending_abort_ = false;
    pending_motor_off_ = {};
    record_.Publish(seen);
    reconnects_.fetch_add(1, std::memory_order_acq_rel);
    link_.store(static_cast<std::uint8_t>(Link::kBack), std::memory_order_release);
    return;
  }
  backoff_ = std::min(backoff_ * 2, kMaxBackoff);
  next_try_ = std::chrono::steady_clock::now() + backoff_;
}

void AsyncBoard::Loop() {
  // Execute queued commands in order, then refresh the record; ~1 ms period.
  while (!stop_.load(std::memory_order_acquire)) {
    if (link() == Link::kDown) {
      // Nothing reaches the board now; the safety commands asked for meanwhile are
      // carried out once it is back (after the stop every reconnection sends).
      Request r;
      while (requests_.TryPop(&r)) {
        Discard(r);
        executed_.fetch_add(1, std::memory_order_acq_rel);
      }
      TryReconnect();
      continue;
    }
    Request r;
    int n = 0;
    while (requests_.TryPop(&r)) {
      const BoardResult res = Execute(r);
      if (!res.ok()) {
        faulted_.store(true, std::memory_order_release);
        if (LinkFailure(res.status)) LinkLost(res.status);
      }
      executed_.fetch_add(1, std::memory_order_acq_rel);
      ++n;
      if (link() == Link::kDown) break;
    }
    if (link() == Link::kDown) continue;
    Observed seen = Counted();
    const BoardResult read = inner_->ReadRecord(seen.record);
    if (read.ok()) {
      record_.Publish(seen);
    } else {
      faulted_.store(true, std::memory_order_release);
      if (LinkFailure(read.status)) LinkLost(read.status);
    }
    if (n == 0) std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  Request r;  // drain: a stop or abort queued last must still reach the board
  while (requests_.TryPop(&r)) Execute(r);
}

AsyncBoard::Observed AsyncBoard::Counted() const {
  Observed seen;
  seen.segments_done = segments_done_;
  seen.modes_done = modes_done_;
  seen.ends_done = ends_done_;
  return seen;
}

void AsyncBoard::CountDone(const Request& r) {
  if (r.op == Op::kContourData || r.op == Op::kContourDataExp) ++segments_done_;
  if (r.op == Op::kContourMode) ++modes_done_;
  if (r.op == Op::kEndContour) ++ends_done_;
}

void AsyncBoard::Discard(const Request& r) {
  CountDone(r);  // a streamer waiting on them goes on; the link-lost fault stops it
  if (r.op == Op::kAbort) pending_abort_ = true;
  if (r.op == Op::kMotorOff) pending_motor_off_ = pending_motor_off_ | r.axes;
}

BoardResult AsyncBoard::Execute(const Request& r) {
  CountDone(r);
  switch (r.op) {
    case Op::kSetParameter:
      return inner_->SetParameter(r.parameter, r.axes, r.values);
    case Op::kPositionAbsolute:
      return inner_->PositionAbsolute(r.axes, r.counts);
    case Op::kPositionRelative:
      return inner_->PositionRelative(r.axes, r.counts);
    case Op::kBegin:
      return inner_->Begin(r.axes);
    case Op::kContourMode:
      return inner_->ContourMode(r.axes);
    case Op::kSetContourTime:
      return inner_->SetContourTime(r.number);
    case Op::kContourData:
      return inner_->ContourData(r.counts);
    case Op::kContourDataExp:
      return inner_->ContourData(r.counts, r.number);
    case Op::kEndContour:
      return inner_->EndContour();
    case Op::kServoHere:
      return inner_->ServoHere(r.axes);
    case Op::kMotorOff:
      return inner_->MotorOff(r.axes);
    case Op::kStop:
      return inner_->Stop(r.axes);
    case Op::kAbort:
      return inner_->Abort();
    case Op::kSetSampleTime:
      return inner_->SetSampleTime(r.number);
  }
  return BoardResult::Failed(BoardStatus::kDisconnected);
}

BoardResult AsyncBoard::Enqueue(const Request& r) {
  // Stop, motor-off and abort are how a fault is made safe: they go through
  // even when the board is latched faulted; nothing else does.
  const bool safety = r.op == Op::kStop || r.op == Op::kMotorOff || r.op == Op::kAbort;
  if (faulted() && !safety) return BoardResult::Failed(BoardStatus::kDisconnected);
  if (!requests_.TryPush(r)) return BoardResult::Failed(BoardStatus::kTimeout);
  if (r.op == Op::kContourData || r.op == Op::kContourDataExp) ++segments_queued_;
  if (r.op == Op::kContourMode) ++modes_queued_;
  if (r.op == Op::kEndContour) ++ends_queued_;
  return BoardResult::Ok();
}

BoardResult AsyncBoard::ReadRecord(board::DataRecord& out) {
  if (faulted()) {
    const BoardStatus why = link_error();
    return BoardResult::Failed(link() != Link::kUp && why != BoardStatus::kOk
                                   ? why
                                   : BoardStatus::kDisconnected);
  }
  Observed seen;
  switch (record_.TryRead(&seen)) {
    case Snapshot<Observed>::ReadResult::kOk:
      last_ = seen;
      break;
    case Snapshot<Observed>::ReadResult::kContended:
      // The I/O thread was preempted mid-publish (a loaded machine): that is
      // not a lost board. The previous record is one I/O period old (a writer
      // exists only after Start, which read the first); a board that really
      // stops answering faults its thread (faulted_ above).
      seen = last_;
      ++contended_reads_;
      break;
    case Snapshot<Observed>::ReadResult::kEmpty:
      return BoardResult::Failed(BoardStatus::kTimeout);
  }
  out = seen.record;
  // Commands still queued have not reached the board: count them as done.
  const auto pending = static_cast<std::int32_t>(segments_queued_ - seen.segments_done);
  out.contour_buffer_space = std::max(0, out.contour_buffer_space - pending);
  if (modes_queued_ > seen.modes_done) {
    out.contour_state = board::ContourState::kArmed;  // CM not yet executed
    out.contour_underrun = false;                     // a new CM clears it
  }
  if (ends_queued_ > seen.ends_done && out.contour_state == board::ContourState::kOff)
    out.contour_state = board::ContourState::kRunning;  // the end marker still has to run
  return BoardResult::Ok();
}

// Builds and queues one request; the fields a command does not use stay zero.
BoardResult AsyncBoard::Queue(Op op, board::AxisSet axes, const board::PerAxis<std::int32_t>* counts,
                              std::int32_t number) {
  Request r;
  r.op = op;
  r.axes = axes;
  if (counts != nullptr) r.counts = *counts;
  r.number = number;
  return Enqueue(r);
}

BoardResult AsyncBoard::SetParameter(board::AxisParameter p, board::AxisSet axes,
                                     const board::PerAxis<double>& v) {
  Request r;
  r.op = Op::kSetParameter;
  r.parameter = p;
  r.axes = axes;
  r.values = v;
  return Enqueue(r);
}
BoardResult AsyncBoard::GetParameter(board::AxisParameter, board::PerAxis<double>&) {
  return BoardResult::Failed(BoardStatus::kTimeout);  // a blocking query: not on the control thread
}
BoardResult AsyncBoard::PositionAbsolute(board::AxisSet axes, const board::PerAxis<std::int32_t>& c) {
  return Queue(Op::kPositionAbsolute, axes, &c);
}
BoardResult AsyncBoard::PositionRelative(board::AxisSet axes, const board::PerAxis<std::int32_t>& c) {
  return Queue(Op::kPositionRelative, axes, &c);
}
BoardResult AsyncBoard::Begin(board::AxisSet axes) { return Queue(Op::kBegin, axes); }
BoardResult AsyncBoard::ContourMode(board::AxisSet axes) { return Queue(Op::kContourMode, axes); }
BoardResult AsyncBoard::SetContourTime(int exponent) {
  contour_time_ = exponent;
  return Queue(Op::kSetContourTime, {}, nullptr, exponent);
}
BoardResult AsyncBoard::ContourData(const board::PerAxis<std::int32_t>& c) {
  return Queue(Op::kContourData, {}, &c);
}
BoardResult AsyncBoard::ContourData(const board::PerAxis<std::int32_t>& c, int exponent) {
  return Queue(Op::kContourDataExp, {}, &c, exponent);
}
BoardResult AsyncBoard::EndContour() { return Queue(Op::kEndContour); }
BoardResult AsyncBoard::ServoHere(board::AxisSet axes) {
  // Reset or enable once the board answers (a refused command, or a link that came back:
  // its axes were stopped and read again by the I/O thread): the fault clears here, and
  // motion needs a command after this. While the link is down it stays refused.
  if (faulted()) {
    auto back = static_cast<std::uint8_t>(Link::kBack);
    const bool was_back = link_.compare_exchange_strong(
        back, static_cast<std::uint8_t>(Link::kUp), std::memory_order_acq_rel);
    if (was_back || link() == Link::kUp) faulted_.store(false, std::memory_order_release);
  }
  return Queue(Op::kServoHere, axes);
}
BoardResult AsyncBoard::MotorOff(board::AxisSet axes) { return Queue(Op::kMotorOff, axes); }
BoardResult AsyncBoard::Stop(board::AxisSet axes) { return Queue(Op::kStop, axes); }
BoardResult AsyncBoard::Abort() { return Queue(Op::kAbort); }
BoardResult AsyncBoard::SetSampleTime(std::int32_t us) {
  sample_time_us_ = us;
  return Queue(Op::kSetSampleTime, {}, nullptr, us);
}
BoardResult AsyncBoard::GetSampleTime(std::int32_t& us) {
  us = sample_time_us_;
  return BoardResult::Ok();
}
BoardResult AsyncBoard::GetContourTime(int& exponent) {
  exponent = contour_time_;
  return BoardResult::Ok();
}

}  // namespace tactus::control
