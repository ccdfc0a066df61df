# The viewer: the C++ side (the model's shapes, a run replayed frame by frame, the page's data,
# pictures through headless Chromium) and the page itself (page/: three.js from npm, bundled by
# esbuild into one self-contained HTML template). See README.md.
handexo_add_library(NAME viewer SIMBODY_PCH
    SOURCES
        src/ChildProcess.cpp
        src/DrawnPath.cpp
        src/MeshFile.cpp
        src/RunReplay.cpp
        src/SceneShapes.cpp
        src/Snapshot.cpp
        src/SnapshotRun.cpp
        src/ViewerData.cpp
        src/ViewerPage.cpp
    PUBLIC_DEPS handexo::study handexo::devices handexo::muscles handexo::core
        nlohmann_json::nlohmann_json)

set(HANDEXO_VIEWER_PAGE ${CMAKE_CURRENT_BINARY_DIR}/handexo-viewer.html)
target_compile_definitions(handexo_viewer PRIVATE HANDEXO_VERSION="${PROJECT_VERSION}"
    HANDEXO_BUILD_VIEWER_PAGE="${HANDEXO_VIEWER_PAGE}"
    HANDEXO_INSTALLED_VIEWER_PAGE="${CMAKE_INSTALL_FULL_DATADIR}/handexo/viewer/handexo-viewer.html")

# The page template, only where Node.js and npm are installed: `npm ci` installs the pinned
# three.js and esbuild (package-lock.json) into viewer/node_modules, build.mjs bundles page/ into
# one HTML file. Without them the rest builds and `handexo view` says what to install.
find_program(HANDEXO_NODE NAMES node nodejs)
find_program(HANDEXO_NPM npm)
if(HANDEXO_NODE AND HANDEXO_NPM)
    set(modules ${CMAKE_CURRENT_SOURCE_DIR}/node_modules)
    add_custom_command(OUTPUT ${modules}/.package-lock.json
        COMMAND ${HANDEXO_NPM} ci --no-audit --no-fund --loglevel=error
        WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
        DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
        COMMENT "npm ci: three.js and esbuild as package-lock.json pins them")
    file(GLOB page_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/page/*)
    add_custom_command(OUTPUT ${HANDEXO_VIEWER_PAGE}
        COMMAND ${HANDEXO_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs --out ${HANDEXO_VIEWER_PAGE}
        WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
        DEPENDS ${page_sources} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs ${modules}/.package-lock.json
        COMMENT "esbuild: the viewer page template")
    add_custom_target(handexo_viewer_page ALL DEPENDS ${HANDEXO_VIEWER_PAGE})
    install(FILES ${HANDEXO_VIEWER_PAGE} DESTINATION ${CMAKE_INSTALL_DATADIR}/handexo/viewer)
else()
    message(STATUS "handexo: Node.js or npm not found; the viewer page is not built "
                   "(apt-get install nodejs npm)")
endif()
