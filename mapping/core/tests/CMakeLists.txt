orchard_add_gtest(mapping_core_test
  SOURCES svd_alignment_test.cpp range_image_test.cpp segmentation_test.cpp features_test.cpp
          deskew_test.cpp descriptor_test.cpp pose_graph_test.cpp slam_pipeline_test.cpp
          registration_real_test.cpp kitti_odometry_test.cpp point_index_test.cpp loop_closure_test.cpp
          voxel_cap_test.cpp voxel_test.cpp gnss_seed_test.cpp ground_tilt_test.cpp

  LIBS orchard::mapping_core
  TIMEOUT 120)

# The pipeline on the simulated vineyard (it needs tools/vineyard) is tested in tests/mapping.

# The back end on its own thread (a thread per test process; no shared ports or files).
orchard_add_gtest(mapping_back_end_test
  SOURCES back_end_test.cpp LIBS orchard::mapping_core TIMEOUT 300)

# Loop closure on a revisit against the synthetic scene's true poses (its own target: slow ICP).
orchard_add_gtest(mapping_loop_revisit_test
  SOURCES loop_revisit_test.cpp LIBS orchard::mapping_core TIMEOUT 120)
