# hymesh: step-by-step 2-D hybrid mesh generation after J. Kucwaj (CAMES, 2000).
# Layers (see README "Layout"): core (no GL) <- render (GL 3.3 calls) <- headless (OSMesa) <- cli;
# viewer (GLFW + Dear ImGui) uses render and core. Every dependency is a Debian package.
cmake_minimum_required(VERSION 3.25)
project(hymesh VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(HYMESH_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)
option(HYMESH_WERROR "Treat warnings as errors" OFF)
option(HYMESH_BUILD_VIEWER "Build the interactive viewer hymesh-view (GLFW, Dear ImGui)" ON)
option(HYMESH_BUILD_BENCH "Build the benchmark programs of bench/" ON)
if(HYMESH_WERROR)
  list(APPEND HYMESH_WARNINGS -Werror)
endif()

# ---- hardening builds (scripts/test.sh; README "Robustness"): both off by default ----
option(HYMESH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HYMESH_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; implies the sanitizers)" OFF)
if(HYMESH_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "HYMESH_FUZZ needs clang++ (cmake -DCMAKE_CXX_COMPILER=clang++ ...)")
endif()
if(HYMESH_SANITIZE OR HYMESH_FUZZ)
  set(HYMESH_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_compile_options(${HYMESH_SANITIZER_FLAGS})
  add_link_options(${HYMESH_SANITIZER_FLAGS})
endif()
if(HYMESH_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# ---- the browser build (emcmake; scripts/web.sh): its own targets in cmake/web.cmake ----
if(EMSCRIPTEN)
  include(cmake/web.cmake)
  return()
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(fmt REQUIRED)  # Debian libfmt-dev: narration and messages
# CLI11 (Debian libcli11-dev, header-only) reads the command line of the hymesh program.
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)

# ---- the font of canvas and figure text (Debian fonts-dejavu-core), embedded at build time ----
set(HYMESH_FONT /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf CACHE FILEPATH
    "DejaVu Sans TrueType file compiled into the program for canvas and figure text")
if(NOT EXISTS "${HYMESH_FONT}")
  message(FATAL_ERROR "hymesh: the font ${HYMESH_FONT} is missing: install Debian's fonts-dejavu-core "
                      "(scripts/install-deps.sh) or pass -DHYMESH_FONT=/path/to/DejaVuSans.ttf")
endif()
set(HYMESH_FONT_CPP ${CMAKE_BINARY_DIR}/generated/embedded_font.cpp)
add_custom_command(
  OUTPUT ${HYMESH_FONT_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${HYMESH_FONT_CPP} -DFONT=${HYMESH_FONT}
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_font.cmake
  DEPENDS ${HYMESH_FONT} ${CMAKE_SOURCE_DIR}/cmake/embed_font.cmake
  COMMENT "Embedding the font")

# ---- core: geometry, domain, sizing, stages, mesh, io, scene (no GL) ----
file(GLOB_RECURSE HYMESH_CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
add_library(hymesh_core STATIC ${HYMESH_CORE_SOURCES} ${HYMESH_FONT_CPP})
target_include_directories(hymesh_core PUBLIC src/core src)
target_link_libraries(hymesh_core PUBLIC glm::glm nlohmann_json::nlohmann_json fmt::fmt)
target_compile_options(hymesh_core PRIVATE ${HYMESH_WARNINGS})
target_compile_definitions(hymesh_core PUBLIC HYMESH_VERSION="${PROJECT_VERSION}")
# Exact predicates rely on IEEE double arithmetic without fused or extended intermediates.
set_source_files_properties(src/core/geometry/predicates.cpp cmake/web_libm.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")

# ---- shaders embedded at build time ----
file(GLOB HYMESH_SHADERS CONFIGURE_DEPENDS shaders/*.vert shaders/*.frag)
set(HYMESH_SHADER_CPP ${CMAKE_BINARY_DIR}/generated/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${HYMESH_SHADER_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${HYMESH_SHADER_CPP} -DSHADER_DIR=${CMAKE_SOURCE_DIR}/shaders
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${HYMESH_SHADERS} ${CMAKE_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders")

# ---- render: GL 3.3 core calls only (resolved against libGL or libOSMesa at the final link) ----
file(GLOB HYMESH_RENDER_SOURCES CONFIGURE_DEPENDS src/render/*.cpp)
add_library(hymesh_render STATIC ${HYMESH_RENDER_SOURCES} ${HYMESH_SHADER_CPP})
target_link_libraries(hymesh_render PUBLIC hymesh_core)
target_compile_options(hymesh_render PRIVATE ${HYMESH_WARNINGS})

# ---- headless: OSMesa context + render + PNG + GIF ----
# giflib (Debian libgif-dev) encodes `hymesh animate` GIFs; it ships no CMake or pkg-config file.
find_path(GIF_INCLUDE_DIR gif_lib.h REQUIRED)
find_library(GIF_LIBRARY gif REQUIRED)
file(GLOB HYMESH_HEADLESS_SOURCES CONFIGURE_DEPENDS src/headless/*.cpp)
add_library(hymesh_headless STATIC ${HYMESH_HEADLESS_SOURCES})
target_include_directories(hymesh_headless PUBLIC ${GIF_INCLUDE_DIR})
target_link_libraries(hymesh_headless PUBLIC hymesh_render PkgConfig::OSMESA stb ${GIF_LIBRARY})
target_compile_options(hymesh_headless PRIVATE ${HYMESH_WARNINGS})

# ---- cli: the hymesh program (its commands a library, so the command-line fuzz target runs them) ----
file(GLOB HYMESH_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
list(REMOVE_ITEM HYMESH_CLI_SOURCES ${CMAKE_SOURCE_DIR}/src/cli/main.cpp)
add_library(hymesh_cli STATIC ${HYMESH_CLI_SOURCES})
target_include_directories(hymesh_cli PUBLIC ${CLI11_INCLUDE_DIR})
target_link_libraries(hymesh_cli PUBLIC hymesh_headless)
target_compile_options(hymesh_cli PRIVATE ${HYMESH_WARNINGS})
add_executable(hymesh src/cli/main.cpp)
target_link_libraries(hymesh PRIVATE hymesh_cli)
target_compile_options(hymesh PRIVATE ${HYMESH_WARNINGS})

# ---- viewer: GLFW + Dear ImGui window (with HYMESH_BUILD_VIEWER, when src/viewer has sources) ----
file(GLOB HYMESH_VIEWER_SOURCES CONFIGURE_DEPENDS src/viewer/*.cpp src/viewer/panels/*.cpp)
if(HYMESH_BUILD_VIEWER AND HYMESH_VIEWER_SOURCES)
  pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  # The viewer's GUI-free session (src/viewer/session): unit-tested without a window.
  file(GLOB HYMESH_VIEWER_SESSION_SOURCES CONFIGURE_DEPENDS src/viewer/session/*.cpp)
  add_library(hymesh_viewer_session STATIC ${HYMESH_VIEWER_SESSION_SOURCES})
  target_link_libraries(hymesh_viewer_session PUBLIC hymesh_core)
  target_compile_options(hymesh_viewer_session PRIVATE ${HYMESH_WARNINGS})
  target_compile_definitions(hymesh_viewer_session PRIVATE HYMESH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set(IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
  add_executable(hymesh-view ${HYMESH_VIEWER_SOURCES}
                 ${IMGUI_BACKENDS}/imgui_impl_glfw.cpp ${IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
  target_include_directories(hymesh-view PRIVATE /usr/include/imgui /usr/include/imgui/backends)
  target_link_libraries(hymesh-view PRIVATE hymesh_viewer_session hymesh_render PkgConfig::GLFW PkgConfig::IMGUI GL stb)
  target_compile_options(hymesh-view PRIVATE ${HYMESH_WARNINGS})
  target_compile_definitions(hymesh-view PRIVATE HYMESH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  # The OpenGL3 backend calls GL directly (prototypes from a force-included header), not its own loader.
  set_source_files_properties(${IMGUI_BACKENDS}/imgui_impl_opengl3.cpp PROPERTIES
    COMPILE_OPTIONS "-include;${CMAKE_SOURCE_DIR}/src/viewer/imgui_gl_loader.hpp"
    COMPILE_DEFINITIONS IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
endif()

# ---- tests ----
include(CTest)
if(BUILD_TESTING)
  find_package(Catch2 REQUIRED)
  include(Catch)
  add_library(hymesh_catch_main STATIC tests/catch_main.cpp)
  target_link_libraries(hymesh_catch_main PUBLIC Catch2::Catch2)

  file(GLOB HYMESH_UNIT_TESTS CONFIGURE_DEPENDS tests/unit/*.cpp)
  # The exit-status helper of the program (src/cli/report.cpp) is tested here too: it needs only the core.
  # cmake/web_libm.cpp: the browser build's hypot, checked against the native one (test_web_libm.cpp).
  add_executable(hymesh_unit_tests ${HYMESH_UNIT_TESTS} src/cli/report.cpp cmake/web_libm.cpp)
  target_link_libraries(hymesh_unit_tests PRIVATE hymesh_core hymesh_catch_main)
  target_compile_options(hymesh_unit_tests PRIVATE ${HYMESH_WARNINGS})
  target_compile_definitions(hymesh_unit_tests PRIVATE HYMESH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  catch_discover_tests(hymesh_unit_tests TEST_PREFIX "unit: ")

  if(TARGET hymesh_viewer_session)
    file(GLOB HYMESH_VIEWER_TESTS CONFIGURE_DEPENDS tests/viewer/*.cpp)
    add_executable(hymesh_viewer_tests ${HYMESH_VIEWER_TESTS})
    target_link_libraries(hymesh_viewer_tests PRIVATE hymesh_viewer_session hymesh_catch_main stb)
    target_compile_options(hymesh_viewer_tests PRIVATE ${HYMESH_WARNINGS})
    target_compile_definitions(hymesh_viewer_tests PRIVATE HYMESH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    catch_discover_tests(hymesh_viewer_tests TEST_PREFIX "viewer: ")
  endif()

  file(GLOB HYMESH_SNAPSHOT_TESTS CONFIGURE_DEPENDS tests/snapshot/*.cpp)
  if(HYMESH_SNAPSHOT_TESTS)
    add_executable(hymesh_snapshot_tests ${HYMESH_SNAPSHOT_TESTS})
    target_link_libraries(hymesh_snapshot_tests PRIVATE hymesh_headless hymesh_catch_main)
    target_compile_options(hymesh_snapshot_tests PRIVATE ${HYMESH_WARNINGS})
    target_compile_definitions(hymesh_snapshot_tests PRIVATE
      HYMESH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" HYMESH_BINARY_DIR="${CMAKE_BINARY_DIR}")
    catch_discover_tests(hymesh_snapshot_tests TEST_PREFIX "snapshot: ")
  endif()

  # Property tests over random domains (tests/property/): their own executable, as they are long.
  file(GLOB HYMESH_PROPERTY_SOURCES CONFIGURE_DEPENDS tests/property/*.cpp)
  if(HYMESH_PROPERTY_SOURCES)
    add_executable(hymesh_property_tests ${HYMESH_PROPERTY_SOURCES})
    target_link_libraries(hymesh_property_tests PRIVATE hymesh_core hymesh_catch_main)
    target_compile_options(hymesh_property_tests PRIVATE ${HYMESH_WARNINGS})
    target_compile_definitions(hymesh_property_tests PRIVATE HYMESH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    catch_discover_tests(hymesh_property_tests TEST_PREFIX "property: ")
  endif()

  # The browser build's tests (tests/web): with HYMESH_WEB_TESTS only, against the site that
  # scripts/web.sh built (HYMESH_WEB_SITE); they fail when it is missing.
  option(HYMESH_WEB_TESTS "Test the browser build in headless Chromium (build it first: scripts/web.sh)" OFF)
  set(HYMESH_WEB_SITE ${CMAKE_SOURCE_DIR}/build-web/site CACHE PATH "The site scripts/web.sh built")
  if(HYMESH_WEB_TESTS)
    add_test(NAME "web: site" COMMAND bash ${CMAKE_SOURCE_DIR}/tests/web/web_site.sh $<TARGET_FILE:hymesh>
             ${CMAKE_SOURCE_DIR} ${HYMESH_WEB_SITE} WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties("web: site" PROPERTIES TIMEOUT 900)
  endif()

  # Command-line tests: the real program on shipped and broken files (tests/cli/*.sh).
  file(GLOB HYMESH_CLI_TESTS CONFIGURE_DEPENDS tests/cli/*.sh)
  foreach(script ${HYMESH_CLI_TESTS})
    get_filename_component(tname ${script} NAME_WE)
    if(tname MATCHES "^viewer_" AND NOT TARGET hymesh-view)
      continue()  # the viewer's tests, without the viewer
    endif()
    add_test(NAME "cli: ${tname}" COMMAND bash ${script} $<TARGET_FILE:hymesh> ${CMAKE_SOURCE_DIR}
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  endforeach()
endif()

# ---- libFuzzer targets (tests/fuzz/fuzz_*.cpp), with HYMESH_FUZZ only ----
if(HYMESH_FUZZ)
  file(GLOB HYMESH_FUZZ_SOURCES CONFIGURE_DEPENDS tests/fuzz/fuzz_*.cpp)
  foreach(src ${HYMESH_FUZZ_SOURCES})
    get_filename_component(fname ${src} NAME_WE)
    add_executable(${fname} ${src} tests/property/random_domain.cpp)
    target_include_directories(${fname} PRIVATE tests/property)
    target_link_libraries(${fname} PRIVATE hymesh_core)
    if(fname STREQUAL "fuzz_command_line")
      target_link_libraries(${fname} PRIVATE hymesh_cli)
    endif()
    target_link_options(${fname} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# ---- benchmarks (programs that report figures; not tests), with HYMESH_BUILD_BENCH ----
if(HYMESH_BUILD_BENCH)
  file(GLOB HYMESH_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
endif()
foreach(src ${HYMESH_BENCH_SOURCES})
  get_filename_component(bname ${src} NAME_WE)
  add_executable(${bname} ${src})
  target_link_libraries(${bname} PRIVATE hymesh_headless)
  target_compile_options(${bname} PRIVATE ${HYMESH_WARNINGS})
endforeach()
# CGAL (header-only, Debian libcgal-dev) is the side-by-side reference of delaunay_bench only.
if(TARGET delaunay_bench AND EXISTS /usr/include/CGAL/Delaunay_triangulation_2.h)
  find_library(HYMESH_GMP gmp)
  find_library(HYMESH_MPFR mpfr)
  if(HYMESH_GMP AND HYMESH_MPFR)
    target_link_libraries(delaunay_bench PRIVATE ${HYMESH_GMP} ${HYMESH_MPFR})
  endif()
endif()
