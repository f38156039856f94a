// The MAVLink transports (transport.hpp): addresses, UDP both ways on the
// loopback, and a serial line through a pseudo-terminal pair.

#include "aerie/mavlink/transport.hpp"

#include <gtest/gtest.h>
#include <pty.h>
#include <unistd.h>

#include <variant>

namespace ml = aerie::mavlink;

namespace {

std::vector<uint8_t> heartbeat_frame(uint8_t seq) {
  ml::Heartbeat h;
  h.type = 2;
  h.autopilot = 12;
  return ml::encode(h, {1, 1}, seq).value();
}

// Polls until `n` frames have come or a second has passed.
std::vector<ml::Frame> receive(ml::Transport& t, ml::Parser& p, size_t n) {
  std::vector<ml::Frame> out;
  for (int i = 0; i < 100 && out.size() < n; ++i) EXPECT_TRUE(t.poll(p, out, 10).ok());
  return out;
}

TEST(LinkAddress, TheThreeFormsAreRead) {
  const auto out = ml::parse_link_address("udp://127.0.0.1:14540").value();
  EXPECT_EQ(out.kind, ml::LinkAddress::Kind::kUdpOut);
  EXPECT_EQ(out.host, "127.0.0.1");
  EXPECT_EQ(out.port, 14540);
  const auto in = ml::parse_link_address("udpin://0.0.0.0:14550").value();
  EXPECT_EQ(in.kind, ml::LinkAddress::Kind::kUdpIn);
  EXPECT_EQ(in.port, 14550);
  const auto serial = ml::parse_link_address("serial:/dev/ttyUSB0:921600").value();
  EXPECT_EQ(serial.kind, ml::LinkAddress::Kind::kSerial);
  EXPECT_EQ(serial.device, "/dev/ttyUSB0");
  EXPECT_EQ(serial.baud, 921600);
}

TEST(LinkAddress, BadAddressesAreOneSentenceNamingThem) {
  struct Case {
    const char* text;
    const char* says;
  };
  for (const Case& c :
       {Case{"tcp://1.2.3.4:5", "expected udp://HOST:PORT"},
        Case{"udp://1.2.3.4", "expected udp://HOST:PORT"},
        Case{"udp://:14540", "expected udp://HOST:PORT"},
        Case{"udp://host:0", "the port must be a whole number from 1 to 65535"},
        Case{"udp://host:70000", "from 1 to 65535"}, Case{"udp://host:14x", "from 1 to 65535"},
        Case{"serial:/dev/ttyS0", "expected udp://HOST:PORT"},
        Case{"serial:/dev/ttyS0:12345", "the baud rate must be one"}}) {
    const auto a = ml::parse_link_address(c.text);
    ASSERT_FALSE(a.ok()) << c.text;
    EXPECT_EQ(a.error().message.rfind(std::string("MAVLink address '") + c.text + "': ", 0), 0u)
        << a.error().message;
    EXPECT_NE(a.error().message.find(c.says), std::string::npos) << a.error().message;
  }
}

TEST(UdpTransport, AListenerAnswersWhoeverReachedIt) {
  ml::LinkAddress in_addr;
  in_addr.kind = ml::LinkAddress::Kind::kUdpIn;
  in_addr.host = "127.0.0.1";
  in_addr.port = 0;  // any free port (the command line asks for one)
  auto server = ml::UdpTransport::open(in_addr).value();
  EXPECT_FALSE(server->has_peer());
  EXPECT_FALSE(server->send(heartbeat_frame(0)).ok());  // nobody to answer yet
  EXPECT_EQ(server->stats().send_errors, 1u);

  ml::LinkAddress out_addr = in_addr;
  out_addr.kind = ml::LinkAddress::Kind::kUdpOut;
  out_addr.port = server->local_port();
  auto client = ml::UdpTransport::open(out_addr).value();
  ASSERT_TRUE(client->send(heartbeat_frame(1)).ok());

  ml::Parser server_parser, client_parser;
  const auto heard = receive(*server, server_parser, 1);
  ASSERT_EQ(heard.size(), 1u);
  EXPECT_EQ(heard[0].sequence, 1);
  EXPECT_TRUE(server->has_peer());
  ASSERT_TRUE(server->send(heartbeat_frame(2)).ok());
  const auto answer = receive(*client, client_parser, 1);
  ASSERT_EQ(answer.size(), 1u);
  EXPECT_EQ(answer[0].sequence, 2);
  EXPECT_TRUE(std::holds_alternative<ml::Heartbeat>(ml::decode(answer[0]).value()));
}

TEST(UdpTransport, AConnectedLinkHearsOnlyItsPeer) {
  ml::LinkAddress in_addr;
  in_addr.kind = ml::LinkAddress::Kind::kUdpIn;
  in_addr.host = "127.0.0.1";
  auto peer = ml::UdpTransport::open(in_addr).value();
  ml::LinkAddress out_addr = in_addr;
  out_addr.kind = ml::LinkAddress::Kind::kUdpOut;
  out_addr.port = peer->local_port();
  auto client = ml::UdpTransport::open(out_addr).value();

  ASSERT_TRUE(client->send(heartbeat_frame(1)).ok());
  ml::Parser p;
  ASSERT_EQ(receive(*peer, p, 1).size(), 1u);
  // Something else sends to the client's port: dropped and counted.
  ml::LinkAddress at_client = out_addr;
  at_client.port = client->local_port();
  auto intruder = ml::UdpTransport::open(at_client).value();
  ASSERT_TRUE(intruder->send(heartbeat_frame(9)).ok());
  ASSERT_TRUE(peer->send(heartbeat_frame(3)).ok());
  ml::Parser cp;
  const auto got = receive(*client, cp, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].sequence, 3);
  std::vector<ml::Frame> more;
  ASSERT_TRUE(client->poll(cp, more, 50).ok());
  EXPECT_TRUE(more.empty());
  EXPECT_EQ(client->stats().foreign_in, 1u);
}

TEST(SerialTransport, FramesCrossAPseudoTerminalInPieces) {
  int master = -1, slave = -1;
  char name[256] = {};
  ASSERT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0);
  const auto address = ml::parse_link_address(std::string("serial:") + name + ":115200").value();
  auto port = ml::SerialTransport::open(address).value();
  // Two frames written in three pieces, with garbage between them.
  std::vector<uint8_t> bytes = heartbeat_frame(4);
  bytes.push_back(0x00);
  bytes.push_back(0x42);
  const auto second = heartbeat_frame(5);
  bytes.insert(bytes.end(), second.begin(), second.end());
  const size_t cut1 = 5, cut2 = bytes.size() - 3;
  ASSERT_EQ(::write(master, bytes.data(), cut1), static_cast<ssize_t>(cut1));
  ml::Parser p;
  std::vector<ml::Frame> out;
  ASSERT_TRUE(port->poll(p, out, 50).ok());
  EXPECT_TRUE(out.empty());  // not a frame yet
  ASSERT_EQ(::write(master, bytes.data() + cut1, cut2 - cut1), static_cast<ssize_t>(cut2 - cut1));
  ASSERT_EQ(::write(master, bytes.data() + cut2, bytes.size() - cut2),
            static_cast<ssize_t>(bytes.size() - cut2));
  for (int i = 0; i < 100 && out.size() < 2; ++i) ASSERT_TRUE(port->poll(p, out, 10).ok());
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].sequence, 4);
  EXPECT_EQ(out[1].sequence, 5);
  EXPECT_EQ(p.stats().garbage_bytes, 2u);
  // And back.
  ASSERT_TRUE(port->send(heartbeat_frame(6)).ok());
  std::vector<uint8_t> echo(64);
  ssize_t n = 0;
  for (int i = 0; i < 100 && n <= 0; ++i) {
    n = ::read(master, echo.data(), echo.size());
    if (n <= 0) ::usleep(10000);
  }
  ASSERT_GT(n, 0);
  echo.resize(static_cast<size_t>(n));
  EXPECT_EQ(echo, heartbeat_frame(6));
  ::close(master);
  ::close(slave);
}

TEST(SerialTransport, ADeviceThatIsNotThereIsNamed) {
  const auto address = ml::parse_link_address("serial:/dev/aerie-no-such-port:57600").value();
  const auto port = ml::SerialTransport::open(address);
  ASSERT_FALSE(port.ok());
  EXPECT_EQ(port.error().message,
            "MAVLink: cannot open /dev/aerie-no-such-port: No such file or directory");
}

}  // namespace
