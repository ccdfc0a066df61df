# What every layer needs and none of it Simbody: attribute tables, the component interface and
# registry, diagnostics, model files, tables and atomic files. signal builds on this alone.
handexo_add_library(NAME base
    SOURCES
        src/AtomicFile.cpp src/Attribute.cpp src/Component.cpp src/Diagnostics.cpp
        src/FiniteCheck.cpp
        src/InputFile.cpp src/ModelSpec.cpp src/Output.cpp src/Registry.cpp src/Table.cpp
        src/XmlModel.cpp
    PUBLIC_DEPS nlohmann_json::nlohmann_json
    PRIVATE_DEPS tinyxml2::tinyxml2)
