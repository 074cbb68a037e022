orchard_add_gtest(mapping_core_test
  SOURCES svd_alignment_test.cpp segmentation_test.cpp features_test.cpp deskew_test.cpp
          descriptor_test.cpp pose_graph_test.cpp
          registration_real_test.cpp kitti_odometry_test.cpp

  LIBS orchard::mapping_core
  TIMEOUT 120)
