aerie_add_library(core
  SOURCES src/random.cpp src/params.cpp src/scheduler.cpp src/duration_text.cpp src/check.cpp
          src/text.cpp src/durable_file.cpp
  DEPS yaml-cpp)

if(AERIE_BUILD_TESTS)
  aerie_add_test(core_test LABELS core
    SOURCES test/params_test.cpp test/random_test.cpp test/timestamp_test.cpp test/scheduler_test.cpp
          test/text_test.cpp test/result_test.cpp
    DEPS aerie::core)
endif()
