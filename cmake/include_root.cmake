# Each target publishes one include root holding only its own folder, under the name its
# includes use (build/include/<target>/<name> -> the folder). A target then sees its own
# headers and those of the targets it links, and an include against the layers (sims
# including evolve/..., render including sims/...) fails to compile, not only to link.
# tests/layers checks that it does.
function(testbed_include_root target name folder)
  set(root "${CMAKE_BINARY_DIR}/include/${target}")
  get_filename_component(parent "${root}/${name}" DIRECTORY)  # evolve/ for evolve/play
  file(MAKE_DIRECTORY "${parent}")
  file(CREATE_LINK "${folder}" "${root}/${name}" SYMBOLIC)  # replaces a stale link
  target_include_directories(${target} PUBLIC "${root}")
endfunction()
