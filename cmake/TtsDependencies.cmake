# Third-party packages, all from Debian 12 (scripts/install_deps.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)

# Bullet in double precision, as pybullet builds it. Every translation unit that includes a
# Bullet header links tts::bullet and so gets BT_USE_DOUBLE_PRECISION; never mix precisions.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
add_library(tts::bullet ALIAS PkgConfig::BULLET)

pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
add_library(tts::urdfdom ALIAS PkgConfig::URDFDOM)

pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(tts::osmesa ALIAS PkgConfig::OSMESA)

pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
add_library(tts::png ALIAS PkgConfig::LIBPNG)

if(TTS_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(TTS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# OpenCV: videos (videoio, with Debian's FFmpeg backend) and drawing (imgproc).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc videoio)

# HDF5 through its C API (datasets in harness/dataset/; ids stay inside that library's .cc files).
find_package(HDF5 REQUIRED COMPONENTS C)

# LibTorch (Debian's libtorch-dev, CPU only) for the learned models of controllers/tts/. Its
# headers are slow to compile: only the *_torch.cc model files include them.
find_package(Torch REQUIRED)
