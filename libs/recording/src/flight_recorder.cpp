#include "aerie/recording/flight_recorder.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>

namespace aerie::recording {

Result<std::unique_ptr<FlightRecorder>> FlightRecorder::open(const std::string& path,
                                                             const RecordOptions& o, bool replace) {
  const auto rate_ok = [](double hz) {
    return std::isfinite(hz) && hz >= 0.0 && hz <= kMaxRecordRate_hz;
  };
  if (!rate_ok(o.ground_rate_hz) || !rate_ok(o.image_rate_hz))
    return Error{"--record: the rates must be in [0, " +
                 std::to_string(static_cast<int>(kMaxRecordRate_hz)) + "] Hz"};
  if (o.jpeg_quality < 1 || o.jpeg_quality > 100)
    return Error{"--record: the JPEG quality must be in [1, 100]"};
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return Error{path + ": is a directory; --record needs a file name (FILE.mcap)"};
  if (!replace && std::filesystem::exists(path, ec))
    return Error{path + ": exists already (give --force to replace it)"};
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) return Error{path + ": cannot create it (" + std::strerror(errno) + ")"};
  return std::unique_ptr<FlightRecorder>(new FlightRecorder(file, path, o));
}

FlightRecorder::FlightRecorder(std::FILE* file, std::string path, const RecordOptions& options)
    : file_(file),
      path_(std::move(path)),
      o_(options),
      publisher_([this](Channel c, Timestamp t, const std::string& json) { publish(c, t, json); },
                 options.jpeg_quality) {
  mcap::WriterOptions w;
  w.profile = "";
  w.library = "aerie";
  w.chunk_size = o_.chunk_bytes;
  w.zstd_level = o_.zstd_level;
  writer_ = std::make_unique<mcap::Writer>([this](std::span<const uint8_t> b) { sink(b); }, w);
  // One schema a message type, one channel a topic: ids in their tables' order.
  for (int i = 0; i < kMessageTypes; ++i) {
    const auto t = static_cast<MessageType>(i);
    const std::string text = json_schema(t);
    writer_->add_schema({static_cast<uint16_t>(i + 1), std::string(schema_name(t)), "jsonschema",
                         std::vector<uint8_t>(text.begin(), text.end())});
  }
  for (size_t i = 0; i < channels().size(); ++i) {
    const ChannelInfo& c = channels()[i];
    writer_->add_channel({static_cast<uint16_t>(i + 1),
                          static_cast<uint16_t>(static_cast<int>(c.type) + 1),
                          std::string(c.topic),
                          "json",
                          {}});
  }
  thread_ = std::thread([this] { run_writer(); });
}

FlightRecorder::~FlightRecorder() {
  if (!closed_) (void)close();
}

// ---- the run's side: copy what is kept, and queue it ----

void FlightRecorder::setup(const runtime::RunSetup& s) {
  push(s, sizeof s + s.planned_W.size() * sizeof(Eigen::Vector3d));
}

void FlightRecorder::tick(const runtime::RunTick& t) {
  // On the ground at the ground rate, but a change of master state is kept
  // at its tick (the state channel's times are then exact).
  if (!t.airborne && t.state == last_state_) {
    if (o_.ground_rate_hz <= 0.0 || !due(last_ground_tick_, t.t, 1.0 / o_.ground_rate_hz)) return;
  }
  if (!t.airborne) last_ground_tick_ = t.t;
  last_state_ = t.state;
  push(t, sizeof t);
}

void FlightRecorder::frame(const runtime::RunFrame& f) {
  const bool image = o_.images && keep_image(f.landing, f.t, o_.image_rate_hz, last_image_);
  if (!image && f.tags.empty()) return;
  OwnedFrame owned{f.t, {}, f.tags};
  if (image) owned.image = f.image;
  const size_t bytes = sizeof owned + owned.image.pixels.size();  // before it is moved
  push(std::move(owned), bytes);
}

void FlightRecorder::event(const autonomy::EventRecord& e) {
  push(e, sizeof e + e.detail.size());
}

void FlightRecorder::push(Item item, size_t bytes) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.empty() || queued_bytes_ + bytes <= o_.queue_bytes; });
  const bool was_empty = queue_.empty();
  queue_.emplace_back(std::move(item), bytes);
  queued_bytes_ += bytes;
  // The writer waits only on an empty queue: a wake-up is needed only then.
  if (was_empty) changed_.notify_all();
}

// ---- the recorder's thread ----

// Takes everything queued at once, writes it, and tells a run waiting on a
// full queue that there is room again.
void FlightRecorder::run_writer() {
  std::deque<std::pair<Item, size_t>> batch;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;  // closing, and everything written
      batch.swap(queue_);
      queued_bytes_ = 0;
    }
    changed_.notify_all();
    for (const auto& [item, bytes] : batch) write(item);
    batch.clear();
  }
}

void FlightRecorder::write(const Item& item) {
  if (error_) return;
  if (const auto* s = std::get_if<runtime::RunSetup>(&item)) publisher_.setup(*s);
  if (const auto* t = std::get_if<runtime::RunTick>(&item)) publisher_.tick(*t);
  if (const auto* f = std::get_if<OwnedFrame>(&item))
    publisher_.frame(f->t, f->image.empty() ? nullptr : &f->image, f->tags);
  if (const auto* e = std::get_if<autonomy::EventRecord>(&item)) publisher_.event(*e);
  if (publisher_.error()) error_ = path_ + ": " + *publisher_.error();
}

void FlightRecorder::publish(Channel c, Timestamp t, const std::string& json) {
  if (error_) return;
  const auto i = static_cast<size_t>(c);
  const auto ns = static_cast<uint64_t>(std::max<int64_t>(t.ns(), 0));
  writer_->write({static_cast<uint16_t>(i + 1), sequence_[i]++, ns, ns,
                  std::span(reinterpret_cast<const uint8_t*>(json.data()), json.size())});
  ++counts_[i];
}

void FlightRecorder::sink(std::span<const uint8_t> bytes) {
  if (error_ || bytes.empty()) return;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size())
    error_ = path_ + ": cannot write it (" + std::strerror(errno) + ")";
  bytes_ += bytes.size();
}

Status FlightRecorder::close() {
  if (closed_) return error_ ? Status(Error{*error_}) : Status{};
  closed_ = true;
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  thread_.join();
  writer_->close();
  if (!error_ && (std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0))
    error_ = path_ + ": cannot write it (" + std::strerror(errno) + ")";
  if (std::fclose(file_) != 0 && !error_)
    error_ = path_ + ": cannot close it (" + std::strerror(errno) + ")";
  file_ = nullptr;
  if (error_) return Error{*error_};
  return {};
}

}  // namespace aerie::recording
