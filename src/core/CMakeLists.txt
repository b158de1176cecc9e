flowfold_module(flowfold_core
  SOURCES error.cpp atomic_file.cpp reproducible_date.cpp file_extension.cpp
  DEPENDS Eigen3::Eigen)
