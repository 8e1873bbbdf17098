# report.html (docs/report-html.md): the sources of quadtwist::html and the plotting library.
# plotly.js comes from the npm registry, pinned by package-lock.json and installed into
# node_modules/ by scripts/setup.sh (npm ci); the build copies it into <build>/assets/ (where
# the tool looks, next to the executable) and the install rule into share/quadtwist/assets.
target_sources(quadtwist PRIVATE
  src/html/encode.cpp
  src/html/markdown.cpp
  src/html/csv.cpp
  src/html/page.cpp
  src/html/page_script.cpp
  src/html/report.cpp)
include(GNUInstallDirs)
set(quadtwist_plotly_dir ${PROJECT_SOURCE_DIR}/node_modules/plotly.js-dist-min)
set(quadtwist_assets_dir ${PROJECT_BINARY_DIR}/assets)
target_compile_definitions(quadtwist PRIVATE
  QUADTWIST_BUILD_ASSETS="${quadtwist_assets_dir}"
  QUADTWIST_INSTALL_ASSETS="${CMAKE_INSTALL_FULL_DATADIR}/quadtwist/assets")
if(EXISTS ${quadtwist_plotly_dir}/plotly.min.js)
  add_custom_command(
    OUTPUT ${quadtwist_assets_dir}/plotly.min.js ${quadtwist_assets_dir}/LICENSE-plotly.txt
    COMMAND ${CMAKE_COMMAND} -E make_directory ${quadtwist_assets_dir}
    COMMAND ${CMAKE_COMMAND} -E copy ${quadtwist_plotly_dir}/plotly.min.js ${quadtwist_assets_dir}/plotly.min.js
    COMMAND ${CMAKE_COMMAND} -E copy ${quadtwist_plotly_dir}/LICENSE ${quadtwist_assets_dir}/LICENSE-plotly.txt
    DEPENDS ${quadtwist_plotly_dir}/plotly.min.js ${quadtwist_plotly_dir}/LICENSE
    COMMENT "report.html assets: plotly.min.js from node_modules")
  add_custom_target(quadtwist_assets ALL
    DEPENDS ${quadtwist_assets_dir}/plotly.min.js ${quadtwist_assets_dir}/LICENSE-plotly.txt)
  add_dependencies(quadtwist quadtwist_assets)
  install(FILES ${quadtwist_assets_dir}/plotly.min.js ${quadtwist_assets_dir}/LICENSE-plotly.txt
          DESTINATION ${CMAKE_INSTALL_DATADIR}/quadtwist/assets)
  set(QUADTWIST_HAVE_ASSETS ON)
else()
  message(STATUS "quadtwist: report.html without plots (no node_modules/plotly.js-dist-min: "
                 "run 'bash scripts/setup.sh', which runs npm ci, then re-run cmake)")
  set(QUADTWIST_HAVE_ASSETS OFF)
endif()
