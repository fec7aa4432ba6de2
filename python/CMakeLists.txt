# python: the dyadsim module (pybind11) over the libraries, built into build/python so that
# PYTHONPATH=build/python python3 -c "import dyadsim" works, and installed by cmake --install.
# NO_EXTRAS: no link-time optimisation, so the module's code is compiled as the rest is.
pybind11_add_module(dyadsim_python MODULE NO_EXTRAS
  module.cpp
  scenario_py.cpp
  partner.cpp
  runs.cpp
)
set_target_properties(dyadsim_python PROPERTIES
  OUTPUT_NAME dyadsim
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python
  CXX_VISIBILITY_PRESET hidden)
target_include_directories(dyadsim_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(dyadsim_python PRIVATE dyadsim_experiment nlohmann_json::nlohmann_json)

# Where Debian's python3 finds modules under the install prefix (/usr/local/lib/python3.11/dist-packages).
set(DYADSIM_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE PATH "Install folder of the dyadsim Python module, under CMAKE_INSTALL_PREFIX")
install(TARGETS dyadsim_python LIBRARY DESTINATION ${DYADSIM_PYTHON_INSTALL_DIR})
