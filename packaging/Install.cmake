# SPDX-License-Identifier: GPL-3.0-or-later
# Installation (GNUInstallDirs) and the Debian package (CPack DEB). Included from the top
# CMakeLists.txt; the executable itself is installed by app/CMakeLists.txt.
#   component `data`: the bundled NetCDF files with stated redistributable terms (left out
#                     with -DOCEANRL_INSTALL_DATA=OFF or by installing other components)
#   everything else:  component `Unspecified` (CMake's default)

set(OCEANRL_APP_ID io.github.oceanrl.OceanRL)
set(OCEANRL_RES ${PROJECT_SOURCE_DIR}/resources)

# Desktop entry, icon and AppStream metadata (of the desktop app: GUI builds only), the MIME
# type of policy files, bash completion.
string(TIMESTAMP OCEANRL_RELEASE_DATE "%Y-%m-%d" UTC)  # honours SOURCE_DATE_EPOCH
configure_file(${OCEANRL_RES}/desktop/${OCEANRL_APP_ID}.metainfo.xml.in
  ${PROJECT_BINARY_DIR}/${OCEANRL_APP_ID}.metainfo.xml @ONLY)
if(OCEANRL_GUI)
  install(FILES ${OCEANRL_RES}/desktop/${OCEANRL_APP_ID}.desktop
    DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${OCEANRL_RES}/icons/oceanrl.svg RENAME ${OCEANRL_APP_ID}.svg
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  install(FILES ${PROJECT_BINARY_DIR}/${OCEANRL_APP_ID}.metainfo.xml
    DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
endif()
install(FILES ${OCEANRL_RES}/desktop/${OCEANRL_APP_ID}.mime.xml RENAME ${OCEANRL_APP_ID}.xml
  DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)
install(FILES ${OCEANRL_RES}/completion/oceanrl.bash RENAME oceanrl
  DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)

# Study presets and the cluster scripts.
install(DIRECTORY ${OCEANRL_RES}/sweeps/ DESTINATION ${CMAKE_INSTALL_DATADIR}/oceanrl/sweeps
  FILES_MATCHING PATTERN "*.json")
install(PROGRAMS ${PROJECT_SOURCE_DIR}/packaging/slurm_sweep.sh
  ${PROJECT_SOURCE_DIR}/packaging/parallel_sweep.sh ${PROJECT_SOURCE_DIR}/packaging/pbs_sweep.sh
  DESTINATION ${CMAKE_INSTALL_DATADIR}/oceanrl/scripts)

# Bundled data: only the files whose terms allow redistribution (data/README.md, "Which
# files ship"). The GLORYS file comes from a repository without a licence and stays out.
set(OCEANRL_PACKAGED_DATA
  caroms_scb_san_pedro_bay_surface_20220101.nc
  rtofs_washington_coast_surface_20241028.nc
  roms_doppio_gulf_of_maine_his_20171101.nc
  roms_nordic4km_norway_avg_subset_20160202.nc
  roms_arctic20km_zlevels_polarstereo_20160201.nc
  roms_wcofs_ncal_offshore_his_20220728.nc
  roms_wcofs_ncal_offshore_surface_20220728.nc
  sfbofs_sf_bay_entrance_regulargrid_20220727.nc
  hfradar_santa_barbara_channel_2km_20171031T16.nc)
if(OCEANRL_INSTALL_DATA)
  list(TRANSFORM OCEANRL_PACKAGED_DATA PREPEND ${PROJECT_SOURCE_DIR}/data/
    OUTPUT_VARIABLE OCEANRL_PACKAGED_DATA_FILES)
  install(FILES ${OCEANRL_PACKAGED_DATA_FILES}
    DESTINATION ${CMAKE_INSTALL_DATADIR}/oceanrl/data COMPONENT data)
endif()

# Documentation: README, licence, credits (DEP-5), the guides and the data provenance.
set(OCEANRL_DOCDIR ${CMAKE_INSTALL_DATADIR}/doc/oceanrl)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${OCEANRL_DOCDIR})
install(FILES ${PROJECT_SOURCE_DIR}/packaging/copyright DESTINATION ${OCEANRL_DOCDIR})
install(FILES ${PROJECT_SOURCE_DIR}/data/README.md RENAME data-README.md
  DESTINATION ${OCEANRL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${OCEANRL_DOCDIR}
  FILES_MATCHING PATTERN "*.md" PATTERN "*.png")

# oceanrl(1) from `oceanrl --help` and each command's --help (help2man; Debian: help2man).
find_program(HELP2MAN_EXECUTABLE help2man)
find_program(GZIP_EXECUTABLE gzip)
if(HELP2MAN_EXECUTABLE)
  set(OCEANRL_MAN ${PROJECT_BINARY_DIR}/man/oceanrl.1)
  if(GZIP_EXECUTABLE)
    set(OCEANRL_MAN_OUT ${OCEANRL_MAN}.gz)
  else()
    set(OCEANRL_MAN_OUT ${OCEANRL_MAN})
  endif()
  add_custom_command(OUTPUT ${OCEANRL_MAN_OUT}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:oceanrl> -DHELP2MAN=${HELP2MAN_EXECUTABLE}
      -DGZIP=${GZIP_EXECUTABLE} -DOUT=${OCEANRL_MAN} -DVERSION=${PROJECT_VERSION}
      -DDATADIR=${OCEANRL_INSTALL_DATADIR}
      -P ${PROJECT_SOURCE_DIR}/packaging/manpage.cmake
    DEPENDS oceanrl ${PROJECT_SOURCE_DIR}/packaging/manpage.cmake
    COMMENT "Generating the oceanrl(1) man page with help2man" VERBATIM)
  add_custom_target(oceanrl_manpage ALL DEPENDS ${OCEANRL_MAN_OUT})
  install(FILES ${OCEANRL_MAN_OUT} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: building without the oceanrl(1) man page "
                 "(Debian: apt install help2man)")
endif()

# The Debian package: `cpack -G DEB` in the build folder (packaging/deb.sh).
find_program(DPKG_EXECUTABLE dpkg)
if(DPKG_EXECUTABLE)
  execute_process(COMMAND ${DPKG_EXECUTABLE} --print-architecture
    OUTPUT_VARIABLE OCEANRL_DEB_ARCH OUTPUT_STRIP_TRAILING_WHITESPACE)
else()
  set(OCEANRL_DEB_ARCH ${CMAKE_SYSTEM_PROCESSOR})
endif()
set(CPACK_PACKAGE_NAME oceanrl)
set(CPACK_PACKAGE_VENDOR "The oceanrl developers")
set(OCEANRL_DEB_MAINTAINER "The oceanrl developers <oceanrl@users.noreply.github.com>"
  CACHE STRING "Maintainer field of the Debian package")
set(CPACK_PACKAGE_CONTACT "${OCEANRL_DEB_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "learn to navigate an AUV on real ocean currents")
set(CPACK_PACKAGE_HOMEPAGE_URL "https://github.com/oceanrl/oceanrl")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE ${OCEANRL_DEB_ARCH})
set(CPACK_DEBIAN_FILE_NAME ${CPACK_PACKAGE_NAME}_${PROJECT_VERSION}_${OCEANRL_DEB_ARCH}.deb)
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
  "Plans missions for autonomous underwater vehicles on real ocean currents and\n"
  "trains a SARSA(lambda) agent with tile coding to reach a goal in the fewest\n"
  "steps, in a desktop app or headless. It reads ROMS and regular-grid NetCDF\n"
  "current fields, scores every learned path against a time-optimal planner,\n"
  "runs parameter studies on all cores (with Slurm and GNU parallel scripts)\n"
  "and ships small real current fields to start from.")
string(REPLACE ";" "" CPACK_DEBIAN_PACKAGE_DESCRIPTION "${CPACK_DEBIAN_PACKAGE_DESCRIPTION}")
# The app draws the real shoreline from GSHHG where it is installed (View > GSHHG shoreline).
# The real coast as an obstacle (--coast gshhg): full and high resolution where the cells
# need them, low for the map's shoreline of large regions.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "gmt-gshhg-full, gmt-gshhg-high, gmt-gshhg-low")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "parallel, ncview")
set(CPACK_GENERATOR DEB)
include(CPack)
