# One GoogleTest executable per library: tests/<library>/*Test.cpp, mirroring <library>/src.
include(GoogleTest)

# handexo_add_test_suite(<library> [SIMBODY] <libraries to link>...): SIMBODY for suites that
# include Simbody (they share its precompiled header).
function(handexo_add_test_suite library)
    cmake_parse_arguments(ARG "SIMBODY" "" "" ${ARGN})
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${library}/*.cpp)
    if(NOT sources)
        return()
    endif()
    set(target handexo_${library}_tests)
    add_executable(${target} ${sources})
    target_link_libraries(${target} PRIVATE ${ARG_UNPARSED_ARGUMENTS} GTest::gtest GTest::gtest_main)
    # tests may reach a library's private headers (src/) to test its internal functions
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
        ${PROJECT_SOURCE_DIR}/${library}/src)
    target_compile_options(${target} PRIVATE ${HANDEXO_WARNINGS})
    target_compile_definitions(${target} PRIVATE
        HANDEXO_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
        HANDEXO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
        HANDEXO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        HANDEXO_EXE="$<TARGET_FILE:handexo>")
    if(ARG_SIMBODY AND HANDEXO_USE_PCH AND TARGET handexo_pch_simbody)
        # the shared PCH is built -fPIC; compile the tests the same way so gcc accepts it
        set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE OFF)
        target_compile_options(${target} PRIVATE -fPIC)
        target_precompile_headers(${target} REUSE_FROM handexo_pch_simbody)
    endif()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

# base's tests read and build small models of core's types
handexo_add_test_suite(base SIMBODY handexo::core)
handexo_add_test_suite(core SIMBODY handexo::core)
handexo_add_test_suite(plot handexo::plot)
handexo_add_test_suite(signal handexo::signal)
handexo_add_test_suite(laws handexo::laws)
# (the Ipopt solver's test links Simbody to check that the system Ipopt runs, not SimTKmath's copy)
handexo_add_test_suite(optim SIMBODY handexo::optim handexo::core)
# (and the adapter's test drives the system Ipopt directly)
target_link_libraries(handexo_optim_tests PRIVATE PkgConfig::IPOPT)
if(TARGET handexo_hardware)
    # the client's tests answer as a servo from a second thread; the device loop's read the
    # session they record with signal's readers
    find_package(Threads REQUIRED)
    handexo_add_test_suite(hardware handexo::hardware handexo::signal Threads::Threads)
endif()
foreach(library muscles devices controllers)
    if(TARGET handexo_${library})
        handexo_add_test_suite(${library} SIMBODY handexo::${library})
    endif()
endforeach()
# OpenSim model files (Simbody-free; the reference data of ../shared is optional)
if(TARGET handexo_opensim)
    handexo_add_test_suite(opensim handexo::opensim)
endif()
if(TARGET handexo_opensim_tests)
    target_compile_definitions(handexo_opensim_tests PRIVATE
        HANDEXO_OPENSIM_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/../shared/reference/opensim")
endif()
# the translation between .osim and handexo models (the same optional reference data)
if(TARGET handexo_osimtranslate)
    handexo_add_test_suite(osimtranslate SIMBODY handexo::osimtranslate)
endif()
if(TARGET handexo_osimtranslate_tests)
    target_compile_definitions(handexo_osimtranslate_tests PRIVATE
        HANDEXO_OPENSIM_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/../shared/reference/opensim")
endif()
# the study layer's suites build the shipped studies, so they read files with every type
foreach(library study analyses batch fit types viewer paper emulator)
    if(TARGET handexo_${library})
        handexo_add_test_suite(${library} SIMBODY handexo::${library} handexo::types)
    endif()
endforeach()
# the command line, run as a user runs it
handexo_add_test_suite(apps SIMBODY handexo::core)
if(TARGET handexo_apps_tests)
    add_dependencies(handexo_apps_tests handexo)
endif()

# the viewer page: its own tests under node, and the page in headless Chromium (skipped, with the
# reason printed, where Chromium is not installed)
if(TARGET handexo_viewer_page)
    set(page_tests colormaps.test.mjs colors.test.mjs params.test.mjs pose.test.mjs)
    add_test(NAME viewer_page COMMAND ${HANDEXO_NODE} --test ${page_tests}
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/viewer/test)
    add_test(NAME viewer_browser COMMAND ${HANDEXO_NODE} browser.test.mjs
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/viewer/test)
    set_tests_properties(viewer_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
        ENVIRONMENT "HANDEXO_EXE=$<TARGET_FILE:handexo>;HANDEXO_MODELS_DIR=${PROJECT_SOURCE_DIR}/models;HANDEXO_TEST_DIR=${CMAKE_CURRENT_BINARY_DIR}/viewer_browser")
endif()
# the fuzz targets' regression runners (and, with HANDEXO_BUILD_FUZZERS, the fuzzers)
add_subdirectory(fuzz)

# plugins of the tests' own (handexo/base/Plugin.h): one that adds a type, one of another version
if(TARGET handexo_apps_tests)
    add_library(handexo_test_plugin MODULE plugins/TestPlugin.cpp)
    add_library(handexo_wrong_version_plugin MODULE plugins/WrongVersionPlugin.cpp)
    target_link_libraries(handexo_test_plugin PRIVATE handexo::base)
    add_dependencies(handexo_apps_tests handexo_test_plugin handexo_wrong_version_plugin)
    target_link_libraries(handexo_apps_tests PRIVATE handexo::base)
    target_compile_definitions(handexo_apps_tests PRIVATE
        HANDEXO_TEST_PLUGIN="$<TARGET_FILE:handexo_test_plugin>"
        HANDEXO_WRONG_VERSION_PLUGIN="$<TARGET_FILE:handexo_wrong_version_plugin>")
endif()
