flowfold_module(flowfold_core
  SOURCES error.cpp atomic_file.cpp reproducible_date.cpp file_extension.cpp json_depth.cpp read_file.cpp temp_files.cpp output_paths.cpp resource_limits.cpp
  DEPENDS Eigen3::Eigen)
