# Installing the library for other projects: headers, static libraries, a CMake package
# (find_package(pilco) with targets pilco::pilco and pilco::<module>) and a pkg-config file.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(pilco_modules GLOBAL PROPERTY PILCO_MODULES)
install(TARGETS ${pilco_modules} pilco_lib pilco_options pilco_arch EXPORT pilcoTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/lib/pilco DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
install(TARGETS pilco RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/pilco)

set(pilco_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/pilco)
install(EXPORT pilcoTargets NAMESPACE pilco:: DESTINATION ${pilco_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/pilcoConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/pilcoConfig.cmake INSTALL_DESTINATION ${pilco_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/pilcoConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/pilcoConfig.cmake ${PROJECT_BINARY_DIR}/pilcoConfigVersion.cmake
        DESTINATION ${pilco_cmake_dir})

# pkg-config: the static libraries from the top of the dependency order down.
set(pilco_pc_libs "")
foreach(module deploy report sweep learn train scenario opt io plant propagation cost policy gp moments core)
  string(APPEND pilco_pc_libs " -lpilco_${module}")
endforeach()
# The instruction set and sanitizers the library was compiled with (see pilco_arch).
set(pilco_pc_arch "")
set(pilco_pc_link "")
if(PILCO_NATIVE)
  set(pilco_pc_arch " -march=native -mno-avx512f")
endif()
if(PILCO_SANITIZE)
  string(APPEND pilco_pc_arch " -fsanitize=address,undefined -fno-omit-frame-pointer")
  set(pilco_pc_link " -fsanitize=address,undefined")
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/pilco.pc.in ${PROJECT_BINARY_DIR}/pilco.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/pilco.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
