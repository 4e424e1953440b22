# `import testbed`: the C++ extension _testbed and the Python package around it, laid out
# in build/python/testbed/ so that PYTHONPATH=build/python finds them.
set(package_dir ${CMAKE_BINARY_DIR}/python/testbed)
pybind11_add_module(_testbed module.cpp acrobot_v1.cpp options.cpp vector_environment.cpp worker_pool.cpp)
target_link_libraries(_testbed PRIVATE testbed_cli)
set_target_properties(_testbed PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

set(package_files __init__.py envs.py multiagent.py runs.py spaces.py vector.py py.typed
                  _testbed.pyi)
foreach(f ${package_files})
  configure_file(testbed/${f} ${package_dir}/${f} COPYONLY)
endforeach()
target_include_directories(_testbed PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The interpreter the extension is built for, which testbed/__init__.py names when another
# one imports it (the extension loads only into that CPython's minor version).
file(WRITE ${package_dir}/_build_info.py
  "# Written by src/python/CMakeLists.txt: the interpreter _testbed was built for.\n"
  "PYTHON = \"${Python3_VERSION}\"\nEXECUTABLE = \"${Python3_EXECUTABLE}\"\n")
