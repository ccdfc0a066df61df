# handexo: a Simbody framework for a human hand wearing a 1-DOF rehabilitation exoskeleton.
cmake_minimum_required(VERSION 3.25)
project(handexo VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HANDEXO_BUILD_TESTS "Build the GoogleTest suites" ON)
option(HANDEXO_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(HANDEXO_WITH_MPI "handexo sweep under mpirun (Debian libopenmpi-dev)" OFF)
option(HANDEXO_USE_PCH "Precompile Simbody.h (cuts a clean build on 2 cores)" ON)
option(HANDEXO_SANITIZE "AddressSanitizer and UndefinedBehaviorSanitizer (with float-cast-overflow)"
    OFF)
option(HANDEXO_BUILD_FUZZERS "libFuzzer targets in tests/fuzz (clang; scripts/fuzz)" OFF)

include(GNUInstallDirs)
include(cmake/Handexo.cmake)
handexo_add_sanitizer_options()

# dependencies: Debian packages only
find_package(Simbody REQUIRED)
handexo_set_simbody_abi_options()
# an installed handexo finds a Simbody outside the system's folders at run time too (its
# libraries share their sonames with Debian's, which must not be taken instead)
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)
find_package(tinyxml2 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

if(HANDEXO_USE_PCH)
    handexo_add_simbody_pch()
endif()

# libraries, each depending only on the ones above it
add_subdirectory(base)
add_subdirectory(core)
foreach(library plot signal laws hardware optim muscles devices opensim osimtranslate controllers
        study analyses
        batch fit types viewer paper emulator)
    if(EXISTS ${PROJECT_SOURCE_DIR}/${library}/CMakeLists.txt)
        add_subdirectory(${library})
    endif()
endforeach()
add_subdirectory(apps)

if(HANDEXO_BUILD_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    add_subdirectory(tests)
elseif(HANDEXO_BUILD_FUZZERS)
    enable_testing()
    add_subdirectory(tests/fuzz)
endif()
if(HANDEXO_BUILD_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
    find_package(benchmark REQUIRED)
    add_subdirectory(bench)
endif()

handexo_install_package()
