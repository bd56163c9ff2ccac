# Output files: unit tests of the CSV writer, atomic writes and the output folder, and a read-back
# of seiche's VTK files with VTK's own Python readers (python3-vtk9).
seiche_add_test(test_io SOURCES test_io_files.cpp LIBS seiche_io)
seiche_add_test(test_checkpoint SOURCES test_checkpoint.cpp LIBS seiche_io)
seiche_add_test(test_sampled_history SOURCES test_sampled_history.cpp LIBS seiche_run)

add_executable(write_vtk_samples write_vtk_samples.cpp)
target_link_libraries(write_vtk_samples PRIVATE seiche_io seiche_warnings)
add_test(NAME io_vtk_readback
         COMMAND ${SEICHE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_vtk_output.py
                 $<TARGET_FILE:write_vtk_samples>)
set_tests_properties(io_vtk_readback PROPERTIES LABELS "io;python" TIMEOUT 60)

add_test(NAME io_plot_csv
         COMMAND ${SEICHE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_csv.py
                 ${PROJECT_SOURCE_DIR}/scripts/plot_csv.py)
set_tests_properties(io_plot_csv PROPERTIES LABELS "io;python" TIMEOUT 120)

add_test(NAME io_paraview_script
         COMMAND ${SEICHE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_paraview_open.py
                 ${PROJECT_SOURCE_DIR}/scripts/paraview_open.py)
set_tests_properties(io_paraview_script PROPERTIES LABELS "io;python" TIMEOUT 60)
