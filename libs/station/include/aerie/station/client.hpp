#pragma once
/// A client of the station's API: the vehicle's link and the `aerie station`
/// commands. Every answer is checked as hostile input, like a request at
/// the station.

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "aerie/core/result.hpp"
#include "aerie/payload/capture_store.hpp"
#include "aerie/station/api.hpp"

namespace httplib {
class Client;
}

namespace aerie::station {

/// One answer: the HTTP status (0: no answer, the station unreachable) and
/// the body, or the station's error sentence.
struct Reply {
  int status = 0;
  std::string body;
  [[nodiscard]] bool ok() const { return status == 200; }
  /// "URL: 409 the upload ... continues at byte N", or why there was no answer.
  [[nodiscard]] std::string describe(const std::string& what) const;
};

struct UploadStatus {
  UploadState state = UploadState::kAbsent;
  int64_t received = 0;
  std::string sha256;
};

class StationClient {
 public:
  /// `url` is http://HOST:PORT or https://HOST:PORT; `token` the bearer token.
  [[nodiscard]] static Result<std::unique_ptr<StationClient>> create(const std::string& url,
                                                                     const std::string& token,
                                                                     double timeout_s = 5.0);
  ~StationClient();
  [[nodiscard]] const std::string& url() const { return url_; }

  [[nodiscard]] Reply get(const std::string& path);
  [[nodiscard]] Reply post(const std::string& path, const std::string& body,
                           const std::string& type = "application/json");
  [[nodiscard]] Reply put(const std::string& path, std::string_view body);

  // The vehicle's calls.
  [[nodiscard]] Result<CheckInReply> checkin(const CheckIn& c);
  /// Announces a capture; the station says how much of it it holds.
  [[nodiscard]] Result<UploadStatus> announce(const payload::StoredCapture& c);
  /// Sends bytes [offset, offset + chunk.size()) of capture `name`.
  [[nodiscard]] Result<UploadStatus> send(const std::string& name, int64_t offset,
                                          std::string_view chunk);
  [[nodiscard]] Status report_flight(const FlightReport& f);
  [[nodiscard]] Status event(double t_s, const std::string& text);
  /// The current mission: version, name, format and the file's text.
  struct Mission {
    int version = 0;
    std::string name, format, text;
  };
  [[nodiscard]] Result<Mission> mission();

  /// True when the last call got no answer (the station down or unreachable).
  [[nodiscard]] bool unreachable() const { return unreachable_; }

 private:
  StationClient(std::string url, std::unique_ptr<httplib::Client> http);
  [[nodiscard]] Result<UploadStatus> upload_status(const Reply& r, const std::string& what);
  std::string url_;
  std::unique_ptr<httplib::Client> http_;
  bool unreachable_ = false;
};

}  // namespace aerie::station
