#include "aerie/runtime/station_link.hpp"

#include <algorithm>

namespace aerie::runtime {

StationLink::StationLink(std::unique_ptr<station::StationClient> client, double mbps, double tick_s)
    : client_(std::move(client)), bytes_per_tick_(mbps * 1e6 / 8.0 * tick_s), tick_s_(tick_s) {}

void StationLink::failed(const std::string& why, const std::string& name) {
  // No answer is the link or the station gone: the transfer resumes later.
  if (client_->unreachable()) {
    if (current_) ++tally_.interruptions;
  } else {
    // A refusal (a name the station holds with other bytes, say): that
    // capture waits for the next time on the pad instead of being offered
    // again every tick; the others go on.
    last_error_ = why;
    refused_.insert(name);
  }
  current_.reset();
}

bool StationLink::start_next(payload::CaptureStore& store) {
  // The store is asked again only once it has taken a capture since it last
  // had nothing to send (a query every tick on the pad would cost).
  if (idle_at_count_ && *idle_at_count_ == store.count()) return false;
  auto next = store.pending(refused_.size() + 1);
  if (!next) return false;
  const auto first = std::find_if(next->begin(), next->end(), [&](const payload::StoredCapture& c) {
    return refused_.count(c.meta.name) == 0;
  });
  if (first == next->end()) {
    idle_at_count_ = store.count();
    return false;
  }
  idle_at_count_.reset();
  Transfer t;
  t.capture = *first;
  auto bytes = store.read(t.capture);
  if (!bytes) {
    last_error_ = bytes.error().message;
    return false;
  }
  t.bytes = std::move(bytes).value();
  // Where the station's copy ends: nothing, part of it, or all of it.
  auto status = client_->announce(t.capture);
  if (!status) {
    failed(status.error().message, t.capture.meta.name);
    return false;
  }
  t.offset = status->received;
  current_ = std::move(t);
  if (status->state == station::UploadState::kComplete) acknowledge(store, status->sha256);
  return true;
}

void StationLink::acknowledge(payload::CaptureStore& store, const std::string& sha256) {
  if (Status s = store.acknowledge(current_->capture.meta.name, sha256); !s) {
    last_error_ = s.error().message;
  } else {
    ++tally_.downlinked;
    tally_.downlinked_bytes += current_->capture.bytes;
  }
  current_.reset();
}

void StationLink::step(Timestamp, bool up, payload::CaptureStore& store) {
  if (!up) {
    if (was_up_ && current_) ++tally_.interruptions;
    was_up_ = false;
    current_.reset();
    refused_.clear();  // offered again the next time on the pad
    idle_at_count_.reset();
    credit_ = 0.0;
    return;
  }
  was_up_ = true;
  credit_ = bytes_per_tick_;
  // At most a few captures a tick: a fast link must not make a tick slow.
  for (int i = 0; i < 64 && credit_ >= 1.0; ++i) {
    if (!current_ && !start_next(store)) break;
    if (!current_) continue;  // complete at the station already
    const auto remaining = static_cast<int64_t>(current_->bytes.size()) - current_->offset;
    const int64_t n = std::min<int64_t>(remaining, static_cast<int64_t>(credit_));
    const std::string_view chunk(
        reinterpret_cast<const char*>(current_->bytes.data()) + current_->offset,
        static_cast<size_t>(n));
    auto status = client_->send(current_->capture.meta.name, current_->offset, chunk);
    if (!status) {
      failed(status.error().message, current_->capture.meta.name);
      break;
    }
    credit_ -= static_cast<double>(n);
    current_->offset = status->received;
    if (status->state == station::UploadState::kComplete) {
      acknowledge(store, status->sha256);
    } else if (status->state == station::UploadState::kAbsent) {
      current_.reset();  // refused (a checksum mismatch): announced again next
    }
  }
  // The share of the tick the bytes took at the link's rate.
  tally_.downlink_s += (bytes_per_tick_ - credit_) / bytes_per_tick_ * tick_s_;
}

std::optional<station::CheckInReply> StationLink::check_in(const station::CheckIn& c) {
  auto reply = client_->checkin(c);
  if (!reply) {
    if (!client_->unreachable()) last_error_ = reply.error().message;
    return std::nullopt;
  }
  return *reply;
}

}  // namespace aerie::runtime
