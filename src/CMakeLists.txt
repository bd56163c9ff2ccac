# One library per part (docs/architecture.md: folder = target = namespace). sph and fem never link
# each other; only coupling sees both.
add_subdirectory(core)
add_subdirectory(config)
add_subdirectory(geometry)
add_subdirectory(io)
add_subdirectory(run)
add_subdirectory(sph)
add_subdirectory(seismic)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fem/CMakeLists.txt)
  add_subdirectory(fem)
endif()
add_subdirectory(casefile)
add_subdirectory(app)
