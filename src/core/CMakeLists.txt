configure_file(version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
# The git hash is refreshed at every build (not only at configure time).
set(git_hash_cpp ${CMAKE_CURRENT_BINARY_DIR}/git_hash.cpp)
add_custom_target(seiche_git_hash
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${git_hash_cpp}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/write_git_hash.cmake
  BYPRODUCTS ${git_hash_cpp}
  COMMENT "" VERBATIM)
add_library(seiche_core
  error.cpp
  logging.cpp
  memory_policy.cpp
  phase_timers.cpp
  progress.cpp
  system_info.cpp
  strings.cpp
  stop_signal.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
  ${git_hash_cpp})
add_dependencies(seiche_core seiche_git_hash)
target_include_directories(seiche_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(seiche_core PUBLIC Eigen3::Eigen spdlog::spdlog fmt::fmt OpenMP::OpenMP_CXX
                      PRIVATE seiche_warnings)
