cmake_minimum_required(VERSION 3.22)
project(cinefleet VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CF_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(GTest REQUIRED)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(OpenSSL REQUIRED)  # SHA-256 for MAVLink signing
find_package(ZLIB REQUIRED)     # CRC-32 of MCAP recordings
find_package(zstd REQUIRED)     # MCAP chunk compression
find_package(LibLZMA REQUIRED)  # PX4's events metadata, xz-compressed
find_package(fcl REQUIRED)
# OMPL: only its own library is linked. Debian's omplConfig.cmake also lists Boost's serialization and
# filesystem .so files, which libompl-dev does not install (libompl.so finds their runtimes itself).
find_package(ompl REQUIRED)
find_library(CF_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIR} NO_DEFAULT_PATH REQUIRED)
find_path(OPENCV_INCLUDE_DIR opencv2/imgproc.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(m core imgproc imgcodecs)
  find_library(OPENCV_${m}_LIB opencv_${m} REQUIRED)
endforeach()
add_library(cf_opencv INTERFACE)
target_include_directories(cf_opencv SYSTEM INTERFACE ${OPENCV_INCLUDE_DIR})
target_link_libraries(cf_opencv INTERFACE ${OPENCV_core_LIB} ${OPENCV_imgproc_LIB} ${OPENCV_imgcodecs_LIB})

# Embeds a text file (a component's config/default.yaml, a QoS profile) into a C++ function
# `std::string_view NAME()` so binaries need no data files at run time.
function(cf_embed_text TARGET NAME FILE)
  file(READ ${FILE} content)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/embedded_${NAME}.cpp)
  file(WRITE ${out}.tmp "#include <string_view>\nnamespace cf::embedded {\nstd::string_view ${NAME}() {\n  return R\"cfembed(${content})cfembed\";\n}\n}  // namespace cf::embedded\n")
  file(COPY_FILE ${out}.tmp ${out} ONLY_IF_DIFFERENT)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FILE})
  target_sources(${TARGET} PRIVATE ${out})
endfunction()

enable_testing()
include(GoogleTest)
function(cf_add_test NAME)
  add_executable(${NAME} ${ARGN})
  target_compile_options(${NAME} PRIVATE ${CF_WARNINGS})
  target_link_libraries(${NAME} PRIVATE GTest::gtest_main GTest::gmock cf_test_support)
  gtest_discover_tests(${NAME} DISCOVERY_TIMEOUT 30 NO_PRETTY_VALUES PROPERTIES LABELS unit)
endfunction()

# A component: its logic library cf_NAME_logic (no DDS), its adapter cf_NAME_component (the DDS side and its
# ComponentSpec, with config/default.yaml built in as NAME_defaults()), its executable cinefleet-EXE (MAIN:
# the spec's run_component) and its unit tests NAME_tests. cinefleet-host links every adapter.
# cf_add_component(NAME EXE exe LOGIC srcs... [ADAPTER srcs...] MAIN src TESTS srcs... [LOGIC_LIBS libs...])
# Without ADAPTER (the discovery server, never hosted: its participant is the server) MAIN is the whole
# executable.
function(cf_add_component name)
  cmake_parse_arguments(C "" "EXE;MAIN" "LOGIC;ADAPTER;TESTS;LOGIC_LIBS" ${ARGN})
  add_library(cf_${name}_logic STATIC ${C_LOGIC})
  target_include_directories(cf_${name}_logic PUBLIC include)
  target_compile_options(cf_${name}_logic PRIVATE ${CF_WARNINGS})
  target_link_libraries(cf_${name}_logic PUBLIC cf_common ${C_LOGIC_LIBS})
  add_executable(cinefleet-${C_EXE} ${C_MAIN})
  target_compile_options(cinefleet-${C_EXE} PRIVATE ${CF_WARNINGS})
  if(C_ADAPTER)
    add_library(cf_${name}_component STATIC ${C_ADAPTER})
    target_compile_options(cf_${name}_component PRIVATE ${CF_WARNINGS})
    target_link_libraries(cf_${name}_component PUBLIC cf_${name}_logic cf_components)
    cf_embed_text(cf_${name}_component ${name}_defaults ${CMAKE_CURRENT_SOURCE_DIR}/config/default.yaml)
    target_link_libraries(cinefleet-${C_EXE} PRIVATE cf_${name}_component)
  else()
    target_link_libraries(cinefleet-${C_EXE} PRIVATE cf_${name}_logic cf_components)
    cf_embed_text(cinefleet-${C_EXE} ${name}_defaults ${CMAKE_CURRENT_SOURCE_DIR}/config/default.yaml)
  endif()
  cf_add_test(${name}_tests ${C_TESTS})
  target_link_libraries(${name}_tests PRIVATE cf_${name}_logic)
endfunction()

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(components)
add_subdirectory(tests/support)
add_subdirectory(onboard)
add_subdirectory(ground)
add_subdirectory(components/host)
add_subdirectory(tests)
