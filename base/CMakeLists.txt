# What every layer needs and none of it Simbody: attribute tables, the component interface and
# registry, diagnostics, model files, tables and atomic files. signal builds on this alone.
handexo_add_library(NAME base
    SOURCES
        src/AtomicFile.cpp src/Attribute.cpp src/Component.cpp src/Diagnostics.cpp
        src/FiniteCheck.cpp src/InputFile.cpp src/ModelSpec.cpp src/Output.cpp src/Plugin.cpp
        src/Registry.cpp src/Table.cpp src/XmlModel.cpp
    PUBLIC_DEPS nlohmann_json::nlohmann_json
    PRIVATE_DEPS tinyxml2::tinyxml2 ${CMAKE_DL_LIBS})
# the version plugins are checked against (handexo/base/Version.h)
configure_file(cmake/Version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/handexo/base/Version.h @ONLY)
target_include_directories(handexo_base PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/handexo/base/Version.h
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/handexo/base)
