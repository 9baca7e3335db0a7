romscope_library(geometry
  SOURCES rigid_fit.cpp gauss_newton_fit.cpp euler.cpp rotation.cpp uncertainty.cpp
  DEPS Eigen3::Eigen)
