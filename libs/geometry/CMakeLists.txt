aerie_add_library(geometry DEPS aerie::core Eigen3::Eigen)

if(AERIE_BUILD_TESTS)
  aerie_add_test(geometry_test LABELS geometry SOURCES test/geometry_test.cpp DEPS aerie::geometry)
endif()
