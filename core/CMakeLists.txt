handexo_add_library(NAME core SIMBODY_PCH
    SOURCES
        src/Attribute.cpp src/AtomicFile.cpp src/Body.cpp src/BodyFrame.cpp src/Component.cpp src/CoordinateSpringDamper.cpp src/CoreTypes.cpp
        src/Diagnostics.cpp src/Gravity.cpp src/Marker.cpp src/Model.cpp src/ModelSpec.cpp
        src/ModelSummary.cpp src/PinJoint.cpp src/Registry.cpp src/SystemBuilder.cpp
        src/Table.cpp src/TwoAxisJoint.cpp src/WeldJoint.cpp src/XmlModel.cpp
    PUBLIC_DEPS SimTKsimbody SimTKmath SimTKcommon Eigen3::Eigen nlohmann_json::nlohmann_json
    PRIVATE_DEPS tinyxml2::tinyxml2)
# see HANDEXO_SIMBODY_ABI_OPTIONS in cmake/Handexo.cmake
target_compile_options(handexo_core PUBLIC ${HANDEXO_SIMBODY_ABI_OPTIONS}
    $<$<NOT:$<CONFIG:Debug>>:-DEIGEN_NO_DEBUG>)
