#pragma once
/// `--record FILE.mcap` (docs/recording.md): a run written as an indexed
/// MCAP file for Foxglove, Lichtblick or any MCAP reader -- the truth, the
/// estimate, the setpoints, the camera's frames with the tags found in them,
/// the pad filter, the scene and the master state.
///
/// The run's thread only copies what it is shown into a bounded queue; a
/// thread of the recorder's own turns it into JSON, encodes the images and
/// compresses the chunks. Messages are written in the order they were shown,
/// so a run and its seed give the same file byte for byte.

#include <array>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <variant>

#include "aerie/core/result.hpp"
#include "aerie/mcap/writer.hpp"
#include "aerie/recording/channel_publisher.hpp"
#include "aerie/recording/channels.hpp"
#include "aerie/runtime/run_observer.hpp"

namespace aerie::recording {

struct RecordOptions {
  /// Ticks while the vehicle is on the ground are kept at this rate; in the
  /// air every tick (the guidance rate, 20 Hz) is.
  double ground_rate_hz = 1.0;
  /// Camera frames outside the landings are kept at most at this rate
  /// (0: none); during a landing every frame is.
  double image_rate_hz = 1.0;
  bool images = true;  ///< false: no /camera/image (the detections are kept)
  int jpeg_quality = 75;
  /// At most this many bytes wait for the recorder's thread; the run waits
  /// when it is full (with the batch being written, twice this at most).
  size_t queue_bytes = size_t{64} << 20;
  size_t chunk_bytes = size_t{4} << 20;
  int zstd_level = 1;  ///< zstd's fastest: smaller than 3 on these files, and cheaper
};

/// The largest accepted values of the options (docs/recording.md).
inline constexpr double kMaxRecordRate_hz = 1000.0;

class FlightRecorder final : public runtime::RunObserver {
 public:
  /// Creates `path` (an existing file is refused unless `replace`).
  [[nodiscard]] static Result<std::unique_ptr<FlightRecorder>> open(const std::string& path,
                                                                    const RecordOptions& options,
                                                                    bool replace = false);
  ~FlightRecorder() override;
  FlightRecorder(const FlightRecorder&) = delete;
  FlightRecorder& operator=(const FlightRecorder&) = delete;

  void setup(const runtime::RunSetup& s) override;
  void tick(const runtime::RunTick& t) override;
  void frame(const runtime::RunFrame& f) override;
  void event(const autonomy::EventRecord& e) override;

  /// Writes what is queued, the summary and the footer, and closes the file;
  /// the first write error, if any (nothing more was written after it).
  [[nodiscard]] Status close();

  /// Messages written per channel (after `close`, all of them).
  [[nodiscard]] const std::array<uint64_t, kChannels>& counts() const { return counts_; }
  [[nodiscard]] uint64_t bytes() const { return bytes_; }
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  struct OwnedFrame {
    Timestamp t;
    msgs::GrayImage image;  ///< empty: the detections only
    std::vector<runtime::FrameTag> tags;
  };
  using Item = std::variant<runtime::RunSetup, runtime::RunTick, OwnedFrame, autonomy::EventRecord>;

  FlightRecorder(std::FILE* file, std::string path, const RecordOptions& options);
  void push(Item item, size_t bytes);
  void run_writer();
  void write(const Item& item);
  void publish(Channel c, Timestamp t, const std::string& json);
  void sink(std::span<const uint8_t> bytes);

  std::FILE* file_;
  std::string path_;
  RecordOptions o_;
  std::unique_ptr<mcap::Writer> writer_;

  // The run's side: what is kept.
  std::optional<Timestamp> last_ground_tick_, last_image_;
  std::string_view last_state_;

  // The queue between the two threads.
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<Item, size_t>> queue_;
  size_t queued_bytes_ = 0;
  bool closing_ = false;
  std::thread thread_;

  // The writer's side.
  ChannelPublisher publisher_;
  std::array<uint32_t, kChannels> sequence_{};
  std::array<uint64_t, kChannels> counts_{};
  uint64_t bytes_ = 0;
  std::optional<std::string> error_;
  bool closed_ = false;
};

}  // namespace aerie::recording
