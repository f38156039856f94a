# MAVLink v2 (v1 accepted on input): the messages aerie sends and reads, their
# encoding derived from one field list per message, framing, a streaming
# parser that counts and drops what is malformed, and signing (OpenSSL's
# SHA-256). Written from the MAVLink specification; no generated code.
aerie_add_library(mavlink
  SOURCES src/codec.cpp src/transport.cpp src/local_ned.cpp src/command_client.cpp
          src/flight_modes.cpp
  DEPS aerie::msgs aerie::geometry aerie::core OpenSSL::Crypto)

if(AERIE_BUILD_TESTS)
  aerie_add_test(mavlink_test LABELS mavlink
    SOURCES test/codec_test.cpp test/transport_test.cpp test/local_ned_test.cpp test/command_client_test.cpp
    DEPS aerie::mavlink)
endif()
