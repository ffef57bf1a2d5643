# Linear-algebra kernels: Eigen only, no I/O. The Riccati solver in one file per stage:
# the shared problem data, the Lyapunov solver, Newton, the sign function, acceptance,
# and the entry points (care_solver.cpp). Also the sweeps' counter-based random numbers
# and their distributions (the same draws on every machine and thread count), the small
# dense QP solver of the safety filter (dense_qp.cpp), and sample quantiles (quantile.cpp).
testbed_add_library(math
  care_acceptance.cpp
  care_newton.cpp
  care_problem.cpp
  care_sign_function.cpp
  care_solver.cpp
  counter_rng.cpp
  dense_qp.cpp
  quantile.cpp
  random_variates.cpp
  lyapunov_solver.cpp)
target_link_libraries(testbed_math PUBLIC Eigen3::Eigen)
