# Every third-party dependency is found here, and only here. The Debian packages
# that provide them are listed in scripts/packages.txt.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
# GeographicLib ships only a find module.
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d videoio)
# libapriltag: the detector is apriltag::apriltag; the image helpers
# (image_u8_destroy, apriltag_to_image's result) live in libapriltag-utils.
find_package(apriltag REQUIRED)
find_package(SQLite3 REQUIRED)
# Camera images are decoded with libpng and libjpeg directly (vision/src/image_codecs.cpp).
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(Threads REQUIRED)
# SHA-256 of the payload's captures (libcrypto).
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)
# The landing station's HTTP server and client. Debian builds cpp-httplib as
# a library with OpenSSL, zlib and Brotli; its pkg-config file carries the
# matching CPPHTTPLIB_*_SUPPORT definitions, which change its classes' layout.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib>=0.11)
# MCAP recordings compress their chunks with Zstandard (libs/mcap).
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd>=1.4)
if(AERIE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(AERIE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
