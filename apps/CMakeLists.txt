find_package(CLI11 REQUIRED)
# the command line: each src/*Command.cpp parses its options and calls one library function
file(GLOB handexo_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_executable(handexo ${handexo_app_sources})
target_link_libraries(handexo PRIVATE handexo::paper handexo::types handexo::fit handexo::batch
    handexo::viewer handexo::signal handexo::emulator handexo::osimtranslate CLI11::CLI11)
target_compile_definitions(handexo PRIVATE HANDEXO_VERSION="${PROJECT_VERSION}"
    HANDEXO_SOURCE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
    HANDEXO_INSTALLED_MODELS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/handexo/models")
target_compile_options(handexo PRIVATE ${HANDEXO_WARNINGS})
# plugins (handexo/base/Plugin.h) bind their calls into handexo to the executable's symbols
set_target_properties(handexo PROPERTIES ENABLE_EXPORTS ON)
install(TARGETS handexo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
