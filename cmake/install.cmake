# geoskel as an installed package: `cmake --install build --prefix P` puts
#   P/include/geoskel/*.hpp               the public headers (version.hpp from the build folder)
#   P/lib/libgeoskel.a, libgeoskel.so     the library, static (geoskel::geoskel) and shared
#                                         (geoskel::geoskel_shared), from the same objects
#   P/bin/geoskel                         the command line
#   P/lib/cmake/geoskel/                  geoskelConfig.cmake, its version file and the targets
#   P/lib/pkgconfig/geoskel.pc            for builds without CMake
# The public headers include only the standard library and each other, so a consumer needs
# none of the private dependencies' headers (nanoflann, Eigen); the static library needs OpenMP
# at link time, which geoskelConfig.cmake finds again.

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The Python module links the static library into a shared object, so its code must be PIC.
set_target_properties(geoskel PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME geoskel)
target_compile_features(geoskel PUBLIC cxx_std_20)

# The shared twin: the static library's objects linked again, not compiled twice.
add_library(geoskel_shared SHARED $<TARGET_OBJECTS:geoskel>)
add_library(geoskel::geoskel_shared ALIAS geoskel_shared)
set_target_properties(geoskel_shared PROPERTIES
  OUTPUT_NAME geoskel
  EXPORT_NAME geoskel_shared
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(geoskel_shared PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                 $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>)
target_compile_features(geoskel_shared PUBLIC cxx_std_20)
# The libraries the objects need at link time: what geoskel links, less the header-only ones.
# A stage that links geoskel to a new library must add it here too.
target_link_libraries(geoskel_shared PRIVATE OpenMP::OpenMP_CXX liblzf::liblzf)

set(GEOSKEL_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/geoskel)

install(TARGETS geoskel geoskel_shared
  EXPORT geoskelTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS geoskel_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/geoskel ${PROJECT_BINARY_DIR}/include/geoskel
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp")

install(EXPORT geoskelTargets
  NAMESPACE geoskel::
  DESTINATION ${GEOSKEL_CMAKE_INSTALL_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/geoskelConfig.cmake.in
  ${PROJECT_BINARY_DIR}/geoskelConfig.cmake
  INSTALL_DESTINATION ${GEOSKEL_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/geoskelConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)  # 0.x: a new minor version may change the API
install(FILES ${PROJECT_BINARY_DIR}/geoskelConfig.cmake
              ${PROJECT_BINARY_DIR}/geoskelConfigVersion.cmake
  DESTINATION ${GEOSKEL_CMAKE_INSTALL_DIR})

# pkg-config: -lgeoskel picks the shared library; `pkg-config --static` adds what the static
# one needs. The prefix is found from the .pc file's own place (${pcfiledir}), so the package
# works under whatever prefix `cmake --install --prefix` was given.
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(GEOSKEL_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  set(GEOSKEL_PC_LIBDIR "${CMAKE_INSTALL_FULL_LIBDIR}")
  set(GEOSKEL_PC_INCLUDEDIR "${CMAKE_INSTALL_FULL_INCLUDEDIR}")
else()
  file(RELATIVE_PATH pc_to_prefix "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
  string(REGEX REPLACE "/$" "" pc_to_prefix "${pc_to_prefix}")
  set(GEOSKEL_PC_PREFIX "\${pcfiledir}/${pc_to_prefix}")
  set(GEOSKEL_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
  set(GEOSKEL_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/geoskel.pc.in ${PROJECT_BINARY_DIR}/geoskel.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/geoskel.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
