# vbrl_vision: camera images to image features (blob_detector.h), the disturbances of a camera
# that misreads (vision_noise.h) and the scene's paint (scene_palette.h): OpenCV stays here.
add_library(vbrl_vision STATIC
  blob_detector.cpp
  lens_undistort.cpp
  vision_noise.cpp)
target_include_directories(vbrl_vision PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(vbrl_vision PUBLIC vbrl_common ${OpenCV_LIBS})
