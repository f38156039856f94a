#pragma once
/// The fuzz targets: one function per parser of outside input, each taking
/// arbitrary bytes. They are linked into two kinds of program:
///   - build-fuzz/fuzz/fuzz_<name>: libFuzzer drives it (scripts/fuzz.sh);
///   - tests/fuzz_replay_test: every input of fuzz/corpus/<name>/ and
///     fuzz/regressions/<name>/ is replayed in the default suite, and under
///     the sanitizers by scripts/test.sh --sanitize.
/// A target returns normally whatever the bytes are; a crash, a sanitizer
/// report, an escaped exception or a hang is a finding.

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace aerie::fuzz {

using Target = void (*)(const uint8_t* data, size_t size);

struct NamedTarget {
  std::string_view name;  ///< also the folder under fuzz/corpus and fuzz/regressions
  Target run;
};

/// Every target, in a fixed order.
[[nodiscard]] const std::vector<NamedTarget>& targets();

void mission(const uint8_t* data, size_t size);          ///< mission YAML, then the planner
void plan(const uint8_t* data, size_t size);             ///< QGroundControl .plan, then the planner
void vehicle(const uint8_t* data, size_t size);          ///< vehicle YAML (with its camera)
void scenario(const uint8_t* data, size_t size);         ///< scenario YAML
void camera(const uint8_t* data, size_t size);           ///< Kalibr camchain, cam0 and cam1
void bundle(const uint8_t* data, size_t size);           ///< tag bundle YAML
void fault_matrix(const uint8_t* data, size_t size);     ///< config/fault-matrix.yaml's format
void overrides(const uint8_t* data, size_t size);        ///< `--duration` text and `--set` lines
void inertialnav(const uint8_t* data, size_t size);      ///< an InertialNav log folder, packed
void image(const uint8_t* data, size_t size);            ///< PNG or JPEG for `aerie detect`
void station_request(const uint8_t* data, size_t size);  ///< an HTTP request to the station
void capture_png(const uint8_t* data, size_t size);      ///< a capture file read back
void mavlink(const uint8_t* data, size_t size);         ///< MAVLink bytes from a serial line or UDP
void camera_channel(const uint8_t* data, size_t size);  ///< the sitl:// camera stream, in pieces
void autopilot_link(const uint8_t* data, size_t size);  ///< datagrams to the autopilot fixture
void campaign(const uint8_t* data, size_t size);        ///< campaign YAML, and a run's CSV file
void recording(const uint8_t* data, size_t size);       ///< an MCAP recording, exported to CSV

}  // namespace aerie::fuzz
