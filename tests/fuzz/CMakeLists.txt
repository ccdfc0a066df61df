# The fuzz targets (FuzzSupport.h). Every build makes each target's regression runner, which
# ctest runs on the target's seed corpus (corpus/NAME) and on every input a finding left behind
# (regressions/NAME); with HANDEXO_BUILD_FUZZERS (clang) the libFuzzer executables too, which
# scripts/fuzz runs.

# handexo_fuzz_target(NAME SOURCE LIBRARIES...)
function(handexo_fuzz_target name source)
    set(libraries ${ARGN})
    set(runner handexo_fuzz_${name}_regressions)
    add_executable(${runner} ${source} RegressionMain.cpp)
    target_link_libraries(${runner} PRIVATE ${libraries})
    target_compile_definitions(${runner} PRIVATE HANDEXO_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
    target_compile_options(${runner} PRIVATE ${HANDEXO_WARNINGS})
    add_test(NAME fuzz_regressions_${name}
        COMMAND ${runner} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
            ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    set_tests_properties(fuzz_regressions_${name} PROPERTIES TIMEOUT 300)
    if(HANDEXO_BUILD_FUZZERS)
        set(fuzzer handexo_fuzz_${name})
        add_executable(${fuzzer} ${source})
        target_link_libraries(${fuzzer} PRIVATE ${libraries})
        target_compile_definitions(${fuzzer} PRIVATE
            HANDEXO_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
        target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
    endif()
endfunction()

handexo_fuzz_target(table FuzzTable.cpp handexo::signal)
handexo_fuzz_target(mat_file FuzzMatFile.cpp handexo::signal)
handexo_fuzz_target(session_file FuzzSessionFile.cpp handexo::signal)
if(TARGET handexo_hardware)
    handexo_fuzz_target(dynamixel_stream FuzzDynamixelStream.cpp handexo::hardware)
    handexo_fuzz_target(force_sensor_stream FuzzForceSensorStream.cpp handexo::hardware)
endif()
if(TARGET handexo_osimtranslate)
    handexo_fuzz_target(osim_file FuzzOsimFile.cpp handexo::osimtranslate)
endif()
if(TARGET handexo_types)
    handexo_fuzz_target(model_xml FuzzModelXml.cpp handexo::types)
    handexo_fuzz_target(sweep_file FuzzSweepFile.cpp handexo::types)
endif()
