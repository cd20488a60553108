# The main job (README's first command): water inrush into the Jigongling karst tunnel (tutorial ex13_tunnel,
# docs/physics.md §8.2) with the paper's reference case R = 6 m, D = 1 m, K = 1 (the scene defaults, strength scale S = 1/15) to t = 2 s at
# the paper's dp = 0.2 m (123,454 particles, 28,444 steps) on 2 ranks (docs/performance.md: about 6.5 minutes on a quiet machine here); its monitors (CSV), hazard summary, plots and
# HDF5/XDMF snapshots go to ${CMAKE_BINARY_DIR}/mainjob; the log goes to run.log, and the terminal shows a progress
# line every 10 s of wall time (-rift_monitor_progress, on standard error) and then the summary.  RIFT_PYTHON comes from RiftStudies.cmake (included first).
set(RIFT_MAINJOB_DIR ${CMAKE_BINARY_DIR}/mainjob)
set(RIFT_MAINJOB_NP 2 CACHE STRING "MPI ranks of the main job")
set(RIFT_MAINJOB_ARGS "-rift_dp 0.2 -ts_max_time 2 -tunnel_monitor_interval 20 -tunnel_snapshot_times 0.25,0.5,0.75,1,1.25,1.5,1.75 -rift_view" CACHE STRING "Options of the main job (ex13_tunnel; renamed when the main job moved to dp 0.2 m, so that an old build directory does not keep dp 0.5 m)")
separate_arguments(_mj_args UNIX_COMMAND "${RIFT_MAINJOB_ARGS}")
if(RIFT_MAINJOB_NP GREATER 1 AND MPIEXEC_EXECUTABLE)
  set(_mj_run ${MPIEXEC_EXECUTABLE} --oversubscribe -n ${RIFT_MAINJOB_NP} $<TARGET_FILE:ex13_tunnel>)
else()
  set(_mj_run $<TARGET_FILE:ex13_tunnel>)
endif()
add_custom_target(mainjob
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${RIFT_MAINJOB_DIR}/hdf5
  COMMAND ${CMAKE_COMMAND} -E make_directory ${RIFT_MAINJOB_DIR}/hdf5
  COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
          ${_mj_run} ${_mj_args} -rift_monitor_progress 10 -rift_output_dir ${RIFT_MAINJOB_DIR}/hdf5 -tunnel_prefix ${RIFT_MAINJOB_DIR}/tunnel > ${RIFT_MAINJOB_DIR}/run.log
  COMMAND ${RIFT_PYTHON} ${PROJECT_SOURCE_DIR}/share/rift/tunnel_plots.py ${RIFT_MAINJOB_DIR}/tunnel_monitor.csv
          --summary ${RIFT_MAINJOB_DIR}/tunnel_summary.md --h5dir ${RIFT_MAINJOB_DIR}/hdf5 --title "R = 6 m, D = 1 m, K = 1" -o ${RIFT_MAINJOB_DIR}
  COMMAND ${RIFT_PYTHON} ${PROJECT_SOURCE_DIR}/share/rift/report.py --summary ${RIFT_MAINJOB_DIR}/tunnel_summary.md --log ${RIFT_MAINJOB_DIR}/run.log
          --images ${RIFT_MAINJOB_DIR}/velocity.png ${RIFT_MAINJOB_DIR}/level.png ${RIFT_MAINJOB_DIR}/cracks.png ${RIFT_MAINJOB_DIR}/pt.png
          ${RIFT_MAINJOB_DIR}/crackmap.png ${RIFT_MAINJOB_DIR}/animation.gif "${RIFT_MAINJOB_DIR}/snapshot_*.png"
          --options "${RIFT_MAINJOB_ARGS} -rift_monitor_progress 10" --title "Rift main job: karst tunnel inrush, R = 6 m, D = 1 m, K = 1" -o ${RIFT_MAINJOB_DIR}/report.html
  COMMAND ${CMAKE_COMMAND} -E cat ${RIFT_MAINJOB_DIR}/tunnel_summary.md
  COMMAND ${CMAKE_COMMAND} -E echo "main job: hazard summary tunnel_summary.md, monitors tunnel_monitor.csv, plots velocity.png level.png cracks.png pt.png snapshot_*.png crackmap.png animation.gif, the report report.html (one page: summary, checks, pictures, options, machine, cost), HDF5 + XDMF: open hdf5/tunnel.xmf in ParaView, log run.log, all in ${RIFT_MAINJOB_DIR}"
  DEPENDS ex13_tunnel
  USES_TERMINAL)
