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
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)

# libcurl (Debian's libcurl4-openssl-dev): the OpenAI-compatible chat client of
# controllers/tts/endpoint/ (endpoint verifier; the planner's endpoint generator).
find_package(CURL REQUIRED)
if(TTS_BUILD_TESTS)
  # cpp-httplib (Debian's libcpp-httplib-dev, a compiled library): the tests' stub chat server.
  pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
  add_library(tts::httplib ALIAS PkgConfig::HTTPLIB)
endif()

# HDF5 through its C API (datasets in harness/dataset/; ids stay inside that library's .cc files).
find_package(HDF5 REQUIRED COMPONENTS C)

# libfranka (optional): the franka backend (robots/franka/) and the FCI emulator. A robot PC has
# Franka's own packages; scripts/install_libfranka.sh builds 0.9.2 (the Panda's) from its
# tarball. The emulator speaks the wire protocol of the research_interface headers of libfranka's
# `common` submodule, which libfranka does not install: they are looked for in the unpacked
# sources the install script keeps (PREFIX/src/libfranka-VERSION), or TTS_FRANKA_COMMON_INCLUDE_DIR.
option(TTS_WITH_FRANKA "Build the franka backend and the FCI emulator when libfranka is found" ON)
set(TTS_HAVE_FRANKA OFF)
if(TTS_WITH_FRANKA)
  find_package(Franka QUIET)
endif()
if(Franka_FOUND)
  set(TTS_HAVE_FRANKA ON)
  get_filename_component(_tts_franka_prefix "${Franka_DIR}/../../.." ABSOLUTE)
  find_path(TTS_FRANKA_COMMON_INCLUDE_DIR research_interface/robot/service_types.h
            HINTS "${_tts_franka_prefix}/src/libfranka-${Franka_VERSION}/common/include" NO_DEFAULT_PATH)
  message(STATUS "libfranka ${Franka_VERSION} found (${Franka_DIR}): building the franka backend; "
                 "research_interface headers: ${TTS_FRANKA_COMMON_INCLUDE_DIR}")
elseif(TTS_WITH_FRANKA)
  message(STATUS "libfranka not found: the franka backend and the FCI emulator are left out "
                 "(scripts/install_libfranka.sh builds libfranka 0.9.2, or point Franka_DIR at an installed one)")
else()
  message(STATUS "TTS_WITH_FRANKA=OFF: the franka backend and the FCI emulator are left out")
endif()

# LibTorch (Debian's libtorch-dev, CPU only) for the learned models of controllers/tts/. Its
# headers are slow to compile: only the *_torch.cc model files include them.
find_package(Torch REQUIRED)
