// The station's API against a real server on a loopback port: who may do
// what (401, 403), what is too large (413), names that try to be paths,
// malformed bodies (400 with one sentence), and a resumable upload.
#include "aerie/station/server.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "aerie/payload/sha256.hpp"
#include "aerie/station/client.hpp"

namespace aerie::station {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class ServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("aerie_station_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    ServerOptions o;
    o.data_dir = dir_ / "data";
    o.port = 0;
    o.validate_mission = [](const std::string& text, const std::string&) -> Result<std::string> {
      if (text.rfind("name: ", 0) != 0) return Error{"mission.yaml:1: name: expected a string"};
      return text.substr(6);
    };
    auto s = Server::create(o);
    ASSERT_TRUE(s.ok()) << s.error().message;
    server_ = std::move(s).value();
    server_->start();
  }
  void TearDown() override {
    server_.reset();
    fs::remove_all(dir_);
  }
  std::unique_ptr<StationClient> client(const std::string& token) {
    return std::move(StationClient::create(server_->url(), token)).value();
  }
  std::unique_ptr<StationClient> vehicle() { return client(server_->tokens().vehicle()); }
  std::unique_ptr<StationClient> op() { return client(server_->tokens().operator_token()); }
  static std::string error_of(const Reply& r) { return json::parse(r.body)["error"]; }

  fs::path dir_;
  std::unique_ptr<Server> server_;
};

TEST_F(ServerTest, ItListensOnLoopbackAndKeepsItsTokensPrivate) {
  EXPECT_EQ(server_->url().rfind("http://127.0.0.1:", 0), 0u);
  for (const char* name : {"vehicle.token", "operator.token"}) {
    const auto perms = fs::status(dir_ / "data" / "tokens" / name).permissions();
    EXPECT_EQ(perms & (fs::perms::group_all | fs::perms::others_all), fs::perms::none) << name;
  }
  EXPECT_NE(server_->tokens().vehicle(), server_->tokens().operator_token());
  EXPECT_TRUE(payload::is_sha256_hex(server_->tokens().vehicle()));
}

TEST_F(ServerTest, EveryRequestButHealthNeedsTheRightToken) {
  auto anyone = client("");
  EXPECT_EQ(anyone->get("/api/v1/health").status, 200);
  EXPECT_EQ(anyone->get("/api/v1/status").status, 401);
  auto wrong = client(std::string(64, 'a'));
  const Reply w = wrong->get("/api/v1/status");
  EXPECT_EQ(w.status, 401);
  EXPECT_EQ(error_of(w), "the bearer token is not one of this station's");
  // The vehicle's token may not command the campaign or upload missions.
  const Reply v = vehicle()->post("/api/v1/commands", R"({"command": "end"})");
  EXPECT_EQ(v.status, 403);
  EXPECT_EQ(error_of(v), "the vehicle token may not do this");
  EXPECT_EQ(vehicle()->post("/api/v1/mission", "name: x", "text/yaml").status, 403);
  // Nor may the operator's pretend to be the vehicle.
  EXPECT_EQ(op()->post("/api/v1/flights", "{}").status, 403);
  EXPECT_EQ(op()->post("/api/v1/commands", R"({"command": "start"})").status, 200);
}

TEST_F(ServerTest, OversizedBodiesAre413) {
  const std::string nine_mb(9u << 20, 'z');
  EXPECT_EQ(vehicle()->put("/api/v1/captures/f0001-000001.png/data?offset=0", nine_mb).status, 413);
  const std::string big_json = "{\"pad\": \"" + std::string(100000, 'p') + "\"}";
  EXPECT_EQ(vehicle()->post("/api/v1/checkin", big_json).status, 413);
  EXPECT_EQ(
      op()->post("/api/v1/mission", "name: " + std::string(2u << 20, 'm'), "text/yaml").status,
      413);
}

TEST_F(ServerTest, NamesThatTryToBePathsAreRefused) {
  for (const char* path : {"/api/v1/captures/..%2F..%2Fstation.sqlite",
                           "/api/v1/captures/..%2F..%2Ftokens%2Fvehicle.token/image",
                           "/api/v1/captures/..%252F..%252Fstation.sqlite"}) {
    // Refused as a name (400) or matching no route once decoded (404).
    const Reply r = op()->get(path);
    EXPECT_TRUE(r.status == 400 || r.status == 404) << path << ": " << r.status;
    EXPECT_EQ(r.body.find(server_->tokens().vehicle()), std::string::npos);
    EXPECT_EQ(r.body.find("SQLite format"), std::string::npos);
  }
  EXPECT_EQ(op()->get("/api/v1/captures/f0001-000001.png%00.txt").status, 400);
  const Reply put = vehicle()->put("/api/v1/captures/..%2Fx/data?offset=0", "abc");
  EXPECT_TRUE(put.status == 400 || put.status == 404) << put.status;
  // Nothing was written outside the data directory.
  EXPECT_FALSE(fs::exists(dir_ / "x"));
}

TEST_F(ServerTest, MalformedJsonIsA400WithOneSentence) {
  const Reply r = vehicle()->post("/api/v1/checkin", "{\"t_s\": ");
  EXPECT_EQ(r.status, 400);
  EXPECT_EQ(error_of(r), "check-in: the body is not valid JSON");
  CheckIn c;
  c.state = "charging";
  std::string bad = c.to_json();
  bad.replace(bad.find("\"soc\":0.0"), 9, "\"soc\":7");
  const Reply s = vehicle()->post("/api/v1/checkin", bad);
  EXPECT_EQ(s.status, 400);
  EXPECT_EQ(error_of(s), "check-in: 'soc' must be within [0.0, 1.0]");
  EXPECT_EQ(op()->post("/api/v1/commands", R"({"command": "fly away"})").status, 400);
}

TEST_F(ServerTest, AnUploadInChunksResumesAndEndsVerified) {
  payload::StoredCapture c;
  c.meta.flight = 1;
  c.meta.seq = 7;
  c.meta.name = payload::capture_name(1, 7);
  c.meta.width_px = c.meta.height_px = 4;
  const std::string data(5000, 'q');
  c.sha256 = payload::sha256_hex(data);
  c.bytes = 5000;
  auto v = vehicle();
  auto a = v->announce(c);
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_EQ(a->state, UploadState::kPartial);
  ASSERT_TRUE(v->send(c.meta.name, 0, std::string_view(data).substr(0, 2000)).ok());
  // A repeated chunk (its answer was lost): the station says where it is.
  auto again = v->send(c.meta.name, 0, std::string_view(data).substr(0, 2000));
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->received, 2000);
  auto done = v->send(c.meta.name, 2000, std::string_view(data).substr(2000));
  ASSERT_TRUE(done.ok());
  EXPECT_EQ(done->state, UploadState::kComplete);
  EXPECT_EQ(done->sha256, c.sha256);
  const json status = json::parse(op()->get("/api/v1/status").body);
  EXPECT_EQ(status["captures_complete"], 1);
  EXPECT_EQ(status["capture_bytes"], 5000);
}

TEST_F(ServerTest, AMissionThatFailsTheChecksIsRefusedWithTheirSentence) {
  const Reply bad = op()->post("/api/v1/mission", "waypoints: []", "text/yaml");
  EXPECT_EQ(bad.status, 422);
  EXPECT_EQ(error_of(bad), "mission.yaml:1: name: expected a string");
  const Reply ok = op()->post("/api/v1/mission", "name: survey", "text/yaml");
  ASSERT_EQ(ok.status, 200);
  EXPECT_EQ(json::parse(ok.body)["version"], 1);
  CheckIn c;
  c.state = "charging";
  auto reply = vehicle()->checkin(c);
  ASSERT_TRUE(reply.ok()) << reply.error().message;
  EXPECT_EQ(reply->mission_version, 1);
  EXPECT_EQ(reply->campaign, Campaign::kWaiting);
  auto m = vehicle()->mission();
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->name, "survey");
  EXPECT_EQ(m->text, "name: survey");
}

TEST_F(ServerTest, TheCampaignFollowsTheOperatorsCommands) {
  auto o = op();
  EXPECT_EQ(o->post("/api/v1/commands", R"({"command": "pause"})").status, 409);
  EXPECT_EQ(o->post("/api/v1/commands", R"({"command": "start"})").status, 200);
  EXPECT_EQ(o->post("/api/v1/commands", R"({"command": "pause"})").status, 200);
  EXPECT_EQ(vehicle()->checkin(CheckIn{})->campaign, Campaign::kPaused);
  EXPECT_EQ(o->post("/api/v1/commands", R"({"command": "resume"})").status, 200);
  EXPECT_EQ(o->post("/api/v1/commands", R"({"command": "end"})").status, 200);
  EXPECT_EQ(vehicle()->checkin(CheckIn{})->campaign, Campaign::kEnded);
}

TEST_F(ServerTest, AStationThatIsGoneIsUnreachableNotAnError) {
  auto v = vehicle();
  server_.reset();
  auto r = v->checkin(CheckIn{});
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(v->unreachable());
}

}  // namespace
}  // namespace aerie::station
