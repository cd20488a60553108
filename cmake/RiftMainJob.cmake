# The main job (README's first command): for now the 2D dam break with its plots; the karst
# tunnel takes its place when it lands.  Results go to ${CMAKE_BINARY_DIR}/mainjob.
if(NOT RIFT_PYTHON)
  find_program(RIFT_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
endif()
set(RIFT_MAINJOB_DIR ${CMAKE_BINARY_DIR}/mainjob)
set(RIFT_MAINJOB_ARGS "-rift_dambreak_nx 50 -rift_output_dir ${RIFT_MAINJOB_DIR}/hdf5 -rift_output_interval 0.1 -rift_view" CACHE STRING "Options of the main job")
separate_arguments(_mj_args UNIX_COMMAND "${RIFT_MAINJOB_ARGS}")
set(_data ${PROJECT_SOURCE_DIR}/share/rift/data)
add_custom_target(mainjob
  COMMAND ${CMAKE_COMMAND} -E make_directory ${RIFT_MAINJOB_DIR}
  COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
          $<TARGET_FILE:ex2_dambreak> ${_mj_args} -dambreak_prefix ${RIFT_MAINJOB_DIR}/dambreak > ${RIFT_MAINJOB_DIR}/summary.txt
  COMMAND ${RIFT_PYTHON} ${PROJECT_SOURCE_DIR}/share/rift/plot_csv.py ${RIFT_MAINJOB_DIR}/dambreak_front_probe.csv --x T --y Z
          --ref ${_data}/dambreak_martin_moyce_a1p125in.csv --ref-x 0 --ref-y 1 --ref-label "Martin-Moyce a=1.125in"
          --ref ${_data}/dambreak_martin_moyce_a2p25in.csv --ref-x 0 --ref-y 1 --ref-label "Martin-Moyce a=2.25in"
          --ref ${_data}/dambreak_koshizuka_oka_exp_pysph.csv --ref-x 0 --ref-y 1 --ref-label "Koshizuka-Oka"
          --xlabel "T = t sqrt(2g/a)" --ylabel "Z = x/a" --title "Dam break surge front" -o ${RIFT_MAINJOB_DIR}/front.png
  COMMAND ${RIFT_PYTHON} ${PROJECT_SOURCE_DIR}/share/rift/plot_csv.py ${RIFT_MAINJOB_DIR}/dambreak_front_probe.csv --x T --y p_probe_over_rho_g_H
          --xlabel "T = t sqrt(2g/a)" --ylabel "p / (rho g H)" --title "Pressure at 0.2 H on the far wall" -o ${RIFT_MAINJOB_DIR}/probe.png
  COMMAND ${CMAKE_COMMAND} -E cat ${RIFT_MAINJOB_DIR}/summary.txt
  COMMAND ${CMAKE_COMMAND} -E echo "main job: plots front.png probe.png, HDF5 + XDMF (open dambreak.xmf in ParaView) in ${RIFT_MAINJOB_DIR}"
  DEPENDS ex2_dambreak
  USES_TERMINAL)
