# The browser build (scripts/web.sh; README "In the browser"): the viewer (src/viewer: the same
# core, Scene, renderer and ImGui panels) compiled by Debian's emscripten for WebAssembly and
# WebGL2 into hymesh.js + hymesh.wasm + hymesh.data (the shipped lessons and domains and the UI
# font, preloaded), next to the hand-written pages of web/ and one page per lesson, all in
# ${CMAKE_BINARY_DIR}/site. Included by CMakeLists.txt instead of the native targets when
# CMAKE_TOOLCHAIN_FILE is emscripten's (emcmake); the native build never reads this file.
# Headers: glm, nlohmann-json, fmt (header-only mode) and stb come from Debian's /usr/include,
# seen through a directory of symlinks (all of /usr/include would bring in glibc's headers);
# Dear ImGui's core and backend sources from HYMESH_IMGUI_DIR (scripts/install-deps.sh --web).
set(HYMESH_IMGUI_DIR "$ENV{HOME}/.cache/hymesh-web/imgui" CACHE PATH
    "Dear ImGui 1.86 sources (imgui.cpp, backends/) from Debian's imgui source package")
if(NOT EXISTS "${HYMESH_IMGUI_DIR}/imgui.cpp" OR NOT EXISTS "${HYMESH_IMGUI_DIR}/backends/imgui_impl_glfw.cpp")
  message(FATAL_ERROR "hymesh: no Dear ImGui sources in ${HYMESH_IMGUI_DIR}: run scripts/install-deps.sh --web "
                      "(or pass -DHYMESH_IMGUI_DIR=...)")
endif()
set(HYMESH_FONT /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf CACHE FILEPATH "DejaVu Sans TrueType file")
if(NOT EXISTS "${HYMESH_FONT}")
  message(FATAL_ERROR "hymesh: the font ${HYMESH_FONT} is missing (Debian fonts-dejavu-core)")
endif()

set(web_inc ${CMAKE_BINARY_DIR}/web-include)
file(MAKE_DIRECTORY ${web_inc})
foreach(dir glm nlohmann fmt stb CLI)
  if(NOT EXISTS /usr/include/${dir})
    message(FATAL_ERROR "hymesh: /usr/include/${dir} is missing (scripts/install-deps.sh installs it)")
  endif()
  file(CREATE_LINK /usr/include/${dir} ${web_inc}/${dir} SYMBOLIC)
endforeach()

set(HYMESH_WEB_FLAGS -sUSE_GLFW=3)
# Exceptions carry the one-line errors (a bad domain file), so catching them is on (emscripten's
# default is off).
add_compile_options(-include ${CMAKE_SOURCE_DIR}/cmake/web_compat.hpp -fexceptions)
add_link_options(-fexceptions)
include_directories(SYSTEM ${web_inc})
add_compile_definitions(FMT_HEADER_ONLY GLM_FORCE_PURE)

# ---- the same core, shaders and renderer as the native build ----
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/generated/embedded_font.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_BINARY_DIR}/generated/embedded_font.cpp -DFONT=${HYMESH_FONT}
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_font.cmake
  DEPENDS ${HYMESH_FONT} ${CMAKE_SOURCE_DIR}/cmake/embed_font.cmake
  COMMENT "Embedding the font")
file(GLOB_RECURSE HYMESH_CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
add_library(hymesh_core STATIC ${HYMESH_CORE_SOURCES} ${CMAKE_BINARY_DIR}/generated/embedded_font.cpp
            ${CMAKE_SOURCE_DIR}/cmake/web_libm.cpp)
target_include_directories(hymesh_core PUBLIC src/core src)
target_compile_options(hymesh_core PRIVATE ${HYMESH_WARNINGS})
target_compile_definitions(hymesh_core PUBLIC HYMESH_VERSION="${PROJECT_VERSION}")
set_source_files_properties(src/core/geometry/predicates.cpp cmake/web_libm.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
set_source_files_properties(src/core/scene/scene.cpp src/core/scene/field.cpp src/core/io/svg.cpp src/core/io/number_format.cpp PROPERTIES
  COMPILE_OPTIONS "-include;${CMAKE_SOURCE_DIR}/cmake/web_to_chars.hpp")

file(GLOB HYMESH_SHADERS CONFIGURE_DEPENDS shaders/*.vert shaders/*.frag)
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/generated/embedded_shaders.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_BINARY_DIR}/generated/embedded_shaders.cpp -DSHADER_DIR=${CMAKE_SOURCE_DIR}/shaders
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${HYMESH_SHADERS} ${CMAKE_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders")
file(GLOB HYMESH_RENDER_SOURCES CONFIGURE_DEPENDS src/render/*.cpp)
add_library(hymesh_render STATIC ${HYMESH_RENDER_SOURCES} ${CMAKE_BINARY_DIR}/generated/embedded_shaders.cpp)
target_link_libraries(hymesh_render PUBLIC hymesh_core)
target_compile_options(hymesh_render PRIVATE ${HYMESH_WARNINGS})

# ---- the viewer: its session, panels and window logic; web_main.cpp instead of main.cpp ----
file(GLOB HYMESH_VIEWER_SESSION_SOURCES CONFIGURE_DEPENDS src/viewer/session/*.cpp)
add_library(hymesh_viewer_session STATIC ${HYMESH_VIEWER_SESSION_SOURCES})
target_link_libraries(hymesh_viewer_session PUBLIC hymesh_core)
target_compile_options(hymesh_viewer_session PRIVATE ${HYMESH_WARNINGS})
target_compile_definitions(hymesh_viewer_session PRIVATE HYMESH_SOURCE_DIR="/hymesh")

file(GLOB HYMESH_VIEWER_SOURCES CONFIGURE_DEPENDS src/viewer/*.cpp src/viewer/panels/*.cpp)
list(REMOVE_ITEM HYMESH_VIEWER_SOURCES ${CMAKE_SOURCE_DIR}/src/viewer/main.cpp)
set(imgui_sources ${HYMESH_IMGUI_DIR}/imgui.cpp ${HYMESH_IMGUI_DIR}/imgui_draw.cpp ${HYMESH_IMGUI_DIR}/imgui_widgets.cpp
    ${HYMESH_IMGUI_DIR}/imgui_tables.cpp ${HYMESH_IMGUI_DIR}/backends/imgui_impl_glfw.cpp
    ${HYMESH_IMGUI_DIR}/backends/imgui_impl_opengl3.cpp)
add_library(hymesh_imgui STATIC ${imgui_sources})
target_include_directories(hymesh_imgui SYSTEM PUBLIC ${HYMESH_IMGUI_DIR} ${HYMESH_IMGUI_DIR}/backends)
# WebGL2 is OpenGL ES 3.0 to the backend.
target_compile_definitions(hymesh_imgui PUBLIC IMGUI_IMPL_OPENGL_ES3)

# Debian's libstb (the native build links it) as one source: the PNG writer of the exports.
set(stb_cpp ${CMAKE_BINARY_DIR}/generated/stb_image_write.cpp)
file(WRITE ${stb_cpp}.in "// Generated by cmake/web.cmake: stb's PNG writer for the browser build.\n"
     "#define STB_IMAGE_WRITE_IMPLEMENTATION\n#include <stb/stb_image_write.h>\n")
configure_file(${stb_cpp}.in ${stb_cpp} COPYONLY)

set(site ${CMAKE_BINARY_DIR}/site)
add_executable(hymesh-web ${HYMESH_VIEWER_SOURCES} ${stb_cpp})
set_target_properties(hymesh-web PROPERTIES OUTPUT_NAME hymesh SUFFIX ".js" RUNTIME_OUTPUT_DIRECTORY ${site})
target_link_libraries(hymesh-web PRIVATE hymesh_viewer_session hymesh_render hymesh_imgui)
target_compile_options(hymesh-web PRIVATE ${HYMESH_WARNINGS})
target_compile_definitions(hymesh-web PRIVATE HYMESH_SOURCE_DIR="/hymesh")
# The lessons (with lessons/domains) at /hymesh/lessons, and the UI font where the native viewer
# looks for it.
file(GLOB_RECURSE HYMESH_WEB_DATA CONFIGURE_DEPENDS lessons/*.json lessons/domains/*)
target_link_options(hymesh-web PRIVATE ${HYMESH_WEB_FLAGS} -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1 -sEXIT_RUNTIME=0 -sINVOKE_RUN=1 -sFORCE_FILESYSTEM=1
  "-sEXPORTED_RUNTIME_METHODS=['ccall','cwrap','UTF8ToString','FS','callMain']"
  "-sEXPORTED_FUNCTIONS=['_main','_malloc','_free']"
  "SHELL:--preload-file ${CMAKE_SOURCE_DIR}/lessons@/hymesh/lessons"
  "SHELL:--preload-file ${HYMESH_FONT}@/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
set_property(TARGET hymesh-web APPEND PROPERTY LINK_DEPENDS ${HYMESH_WEB_DATA})

# ---- hymesh-node: the command line's check, steps, mesh and wall-spacing on the same wasm32 core,
# run by node with the host's files (NODERAWFS): tests/web/node_cli.sh compares its narration and
# meshes with the native program's, which finds a divergence of the wasm build step by step.
# The commands that draw (OSMesa) are left out (HYMESH_CLI_NO_HEADLESS).
set(HYMESH_NODE_CLI_SOURCES src/cli/main.cpp src/cli/command_line.cpp src/cli/options.cpp src/cli/report.cpp
    src/cli/cmd_check_steps.cpp src/cli/cmd_mesh.cpp src/cli/cmd_wall_spacing.cpp)
add_executable(hymesh-node ${HYMESH_NODE_CLI_SOURCES})
set_target_properties(hymesh-node PROPERTIES OUTPUT_NAME hymesh-node SUFFIX ".js")
target_include_directories(hymesh-node PRIVATE src)
target_link_libraries(hymesh-node PRIVATE hymesh_core)
target_compile_options(hymesh-node PRIVATE ${HYMESH_WARNINGS})
target_compile_definitions(hymesh-node PRIVATE HYMESH_CLI_NO_HEADLESS)
target_link_options(hymesh-node PRIVATE -sNODERAWFS=1 -sALLOW_MEMORY_GROWTH=1 -sEXIT_RUNTIME=1 -sENVIRONMENT=node)

# ---- the pages: web/ as it is, plus one generated page per lesson ----
file(GLOB HYMESH_WEB_PAGES CONFIGURE_DEPENDS web/*)
file(GLOB HYMESH_LESSONS CONFIGURE_DEPENDS lessons/*.json)
add_custom_target(hymesh-site ALL
  COMMAND ${CMAKE_COMMAND} -DSITE=${site} -DWEB_DIR=${CMAKE_SOURCE_DIR}/web -DLESSON_DIR=${CMAKE_SOURCE_DIR}/lessons
          -P ${CMAKE_SOURCE_DIR}/cmake/web_pages.cmake
  DEPENDS ${HYMESH_WEB_PAGES} ${HYMESH_LESSONS} ${CMAKE_SOURCE_DIR}/cmake/web_pages.cmake
  COMMENT "Writing the site's pages")
add_dependencies(hymesh-site hymesh-web)
