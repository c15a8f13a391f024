# LAMMPS lists its installed packages (lmp -h, info config) from a header it writes at configure
# time from its own package list. Built from outside the tree, POLYHEDRON is not on that list, so we
# add its name to the header the tree generated.
function(list_polyhedron_as_installed header)
  if(NOT EXISTS ${header})
    message(FATAL_ERROR "${header} not found: this LAMMPS tree writes its package list elsewhere")
  endif()
  file(READ ${header} text)
  if(NOT text MATCHES "\"POLYHEDRON\"")
    string(REPLACE "  NULL\n" "  \"POLYHEDRON\",\n  NULL\n" text "${text}")
    file(WRITE ${header}.tmp "${text}")
    execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different ${header}.tmp ${header})
  endif()
endfunction()
