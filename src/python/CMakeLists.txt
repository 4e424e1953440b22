# `import testbed`: the C++ extension _testbed and the Python package around it, laid out
# in build/python/testbed/ so that PYTHONPATH=build/python finds them.
set(package_dir ${CMAKE_BINARY_DIR}/python/testbed)
pybind11_add_module(_testbed module.cpp acrobot_v1.cpp options.cpp vector_environment.cpp worker_pool.cpp)
target_link_libraries(_testbed PRIVATE testbed_cli)
set_target_properties(_testbed PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

set(package_files __init__.py envs.py multiagent.py runs.py spaces.py vector.py)
foreach(f ${package_files})
  configure_file(testbed/${f} ${package_dir}/${f} COPYONLY)
endforeach()
target_include_directories(_testbed PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
