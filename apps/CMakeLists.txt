find_package(CLI11 REQUIRED)
add_executable(handexo src/main.cpp src/CalibrateCommand.cpp src/CompareCommand.cpp src/PaperCommand.cpp
    src/PaperRobustnessCommand.cpp src/PaperRuns.cpp src/ProcessCommand.cpp
    src/Progress.cpp src/Registry.cpp src/RunCommand.cpp src/SchemaCommand.cpp
    src/SessionPaths.cpp src/SnapshotCommand.cpp src/SweepCommand.cpp src/SynthSessionCommand.cpp
    src/TuneCommand.cpp src/ValidateCommand.cpp src/ViewCommand.cpp)
target_link_libraries(handexo PRIVATE handexo::paper handexo::viewer handexo::studies handexo::signal
    CLI11::CLI11)
target_compile_definitions(handexo PRIVATE HANDEXO_VERSION="${PROJECT_VERSION}"
    HANDEXO_SOURCE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
    HANDEXO_INSTALLED_MODELS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/handexo/models")
target_compile_options(handexo PRIVATE ${HANDEXO_WARNINGS})
# plugins (handexo/base/Plugin.h) bind their calls into handexo to the executable's symbols
set_target_properties(handexo PROPERTIES ENABLE_EXPORTS ON)
if(HANDEXO_WITH_MPI)
    find_package(MPI REQUIRED COMPONENTS CXX)
    target_link_libraries(handexo PRIVATE MPI::MPI_CXX ${CMAKE_DL_LIBS})
    target_compile_definitions(handexo PRIVATE HANDEXO_WITH_MPI)
endif()
install(TARGETS handexo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
