aerie_add_library(vision
  SOURCES
    src/camera_model.cpp
    src/camera_file.cpp
    src/undistorter.cpp
    src/tag_family.cpp
    src/tag_bundle.cpp
    src/tag_detector.cpp
    src/corner_refiner.cpp
    src/bundle_pose.cpp
    src/pose_buffer.cpp
    src/pad_filter.cpp
    src/bundle_calibration.cpp
    src/tag_tracker.cpp
    src/landing_vision.cpp
    src/pad_drawing.cpp
    src/image_file.cpp
    src/image_codecs.cpp
  DEPS aerie::msgs aerie::geometry aerie::core opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d
       apriltag::apriltag
       apriltag-utils PNG::PNG JPEG::JPEG)
target_include_directories(aerie_vision SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})

if(AERIE_BUILD_TESTS)
  aerie_add_test(vision_test LABELS vision
    SOURCES test/camera_model_test.cpp test/vision_files_test.cpp test/pad_filter_test.cpp
            test/calibration_math_test.cpp test/real_photos_test.cpp
            test/corner_refiner_test.cpp test/camchain_test.cpp test/image_file_test.cpp
            test/pad_drawing_test.cpp test/tag_tracker_test.cpp test/gray_image_test.cpp
    DEPS aerie::vision opencv_imgcodecs)
endif()
