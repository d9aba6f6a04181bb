# Generates the C++ types of every IDL file with fastddsgen at build time, without -typeobject, so that
# other vendors' DDS implementations (Cyclone DDS) match our endpoints (see docs/adr/0002).
find_program(FASTDDSGEN fastddsgen REQUIRED)
set(IDL_FILES geometry plan event drone_state vehicle payload target status conflict vision truth)
set(GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/gen/cinefleet/msg)
set(GEN_SRCS)
foreach(f ${IDL_FILES})
  set(outs ${GEN_DIR}/${f}.cxx ${GEN_DIR}/${f}.h ${GEN_DIR}/${f}PubSubTypes.cxx ${GEN_DIR}/${f}PubSubTypes.h)
  add_custom_command(OUTPUT ${outs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${GEN_DIR}
    COMMAND ${FASTDDSGEN} -replace -d ${GEN_DIR} -I ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${f}.idl > /dev/null
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f}.idl ${CMAKE_CURRENT_SOURCE_DIR}/geometry.idl ${CMAKE_CURRENT_SOURCE_DIR}/plan.idl ${CMAKE_CURRENT_SOURCE_DIR}/event.idl ${CMAKE_CURRENT_SOURCE_DIR}/drone_state.idl
    COMMENT "fastddsgen ${f}.idl")
  list(APPEND GEN_SRCS ${GEN_DIR}/${f}.cxx ${GEN_DIR}/${f}PubSubTypes.cxx)
endforeach()
# The IDL itself, as one text of every file in the order above (includes dropped): the OMG IDL schema a
# recording gives each topic (MCAP's "omgidl" encoding), so readers decode its CDR without our code.
set(IDL_TEXT "")
foreach(f ${IDL_FILES})
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/${f}.idl lines)
  foreach(line IN LISTS lines)
    if(NOT line MATCHES "^#include")
      string(APPEND IDL_TEXT "${line}\n")
    endif()
  endforeach()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f}.idl)
endforeach()
file(CONFIGURE OUTPUT ${GEN_DIR}/idl_text.hpp
     CONTENT "#pragma once\n// Generated from idl/*.idl by idl/CMakeLists.txt.\n#include <string_view>\nnamespace cinefleet::msg {\ninline constexpr std::string_view kIdlText = R\"cfidl(\n@IDL_TEXT@)cfidl\";\n}  // namespace cinefleet::msg\n"
     @ONLY)
add_library(cf_idl STATIC ${GEN_SRCS})
target_include_directories(cf_idl SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/gen ${GEN_DIR})
target_link_libraries(cf_idl PUBLIC fastrtps fastcdr)
set_target_properties(cf_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
