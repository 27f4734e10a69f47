# The viewer page's assets (cmake/embed_view_assets.cmake) and zlib (the page's payloads and the
# PNG pictures), attached to the geoskel library targets. Included from the top-level
# CMakeLists.txt after cmake/install.cmake.
find_package(ZLIB REQUIRED)
target_link_libraries(geoskel PRIVATE ZLIB::ZLIB)
if(TARGET geoskel_shared)
  target_link_libraries(geoskel_shared PRIVATE ZLIB::ZLIB)
endif()

set(GEOSKEL_VIEW_ASSETS_CPP ${PROJECT_BINARY_DIR}/generated/view_assets.cpp)
set(GEOSKEL_EMBED_COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                          -DOUTPUT=${GEOSKEL_VIEW_ASSETS_CPP}
                          -P ${PROJECT_SOURCE_DIR}/cmake/embed_view_assets.cmake)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/generated)
# Once now, so the source exists at generation time, then at every build (a later `npm ci` is
# picked up without re-running cmake; unchanged text leaves the file untouched).
execute_process(COMMAND ${GEOSKEL_EMBED_COMMAND} RESULT_VARIABLE embed_status)
if(NOT embed_status EQUAL 0)
  message(FATAL_ERROR "cmake/embed_view_assets.cmake failed")
endif()
add_custom_target(geoskel_view_assets
  COMMAND ${GEOSKEL_EMBED_COMMAND}
  BYPRODUCTS ${GEOSKEL_VIEW_ASSETS_CPP}
  DEPENDS ${PROJECT_SOURCE_DIR}/src/view/view_page.html ${PROJECT_SOURCE_DIR}/src/view/view_app.js
  COMMENT "Inlining the viewer page and three.js"
  VERBATIM)
target_sources(geoskel PRIVATE ${GEOSKEL_VIEW_ASSETS_CPP})
set_source_files_properties(${GEOSKEL_VIEW_ASSETS_CPP} PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)
add_dependencies(geoskel geoskel_view_assets)
if(NOT EXISTS ${PROJECT_SOURCE_DIR}/node_modules/three/build/three.module.js)
  message(STATUS "three.js not installed (node_modules/three): `geoskel view` will say to run "
                 "scripts/install_dependencies.sh; the rest of geoskel builds as usual")
endif()
