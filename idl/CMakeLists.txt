# Generates the C++ types of every IDL file with fastddsgen at build time, without -typeobject, so that
# other vendors' DDS implementations (Cyclone DDS) match our endpoints (see docs/adr/0002).
find_program(FASTDDSGEN fastddsgen REQUIRED)
set(IDL_FILES geometry plan event drone_state vehicle payload target status conflict vision)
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
add_library(cf_idl STATIC ${GEN_SRCS})
target_include_directories(cf_idl SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/gen ${GEN_DIR})
target_link_libraries(cf_idl PUBLIC fastrtps fastcdr)
set_target_properties(cf_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
