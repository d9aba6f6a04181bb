# The visual detector's logic (its component adapter comes with the camera-image topic).
add_library(cf_visual_detector_logic STATIC src/blob_detector.cpp)
target_include_directories(cf_visual_detector_logic PUBLIC include)
target_compile_options(cf_visual_detector_logic PRIVATE ${CF_WARNINGS})
target_link_libraries(cf_visual_detector_logic PUBLIC cf_common cf_opencv)
cf_add_test(visual_detector_tests tests/blob_detector_test.cpp)
target_link_libraries(visual_detector_tests PRIVATE cf_visual_detector_logic)
