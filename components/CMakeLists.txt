add_library(cf_components STATIC src/event_loop.cpp src/participant.cpp src/runner.cpp src/component_spec.cpp
  src/component_host.cpp src/component_startup.cpp src/convert.cpp src/security_documents.cpp src/wire_guard.cpp src/written_counts.cpp
  src/mavlink_port.cpp src/raw_endpoints.cpp)
target_include_directories(cf_components PUBLIC include)
target_compile_options(cf_components PRIVATE ${CF_WARNINGS})
target_link_libraries(cf_components PUBLIC cf_common cf_idl cf_mavlink CLI11::CLI11)
cf_embed_text(cf_components loopback_qos_xml ${PROJECT_SOURCE_DIR}/deploy/qos/loopback.xml)
cf_embed_text(cf_components kit_defaults ${CMAKE_CURRENT_SOURCE_DIR}/config/default.yaml)

cf_add_test(components_tests tests/event_loop_test.cpp tests/endpoints_test.cpp tests/convert_test.cpp
            tests/security_documents_test.cpp tests/wire_guard_test.cpp)
target_link_libraries(components_tests PRIVATE cf_components tinyxml2::tinyxml2)
