# Link-level layering, on a graph of the project's targets.
#
# nodsim_write_link_graph(FILE): at configure time, writes every target's
# direct dependencies (LINK_LIBRARIES and INTERFACE_LINK_LIBRARIES) as
# `set(NODSIM_LINKS_<target> dep;dep)` lines, so a test can check the graph
# the build really has (tests/cmake/check_links.cmake).
#
# nodsim_find_forbidden_link(TARGET FORBIDDEN OUT): walks the graph loaded from
# such a file from TARGET and sets OUT to "TARGET -> ... -> dep" for the first
# dependency in FORBIDDEN that it reaches, or "" when there is none.

function(nodsim_collect_targets dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    nodsim_collect_targets(${sub} sub_targets)
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

function(nodsim_write_link_graph file)
  nodsim_collect_targets(${PROJECT_SOURCE_DIR} targets)
  set(text "# Generated at configure time by tests/cmake/link_rules.cmake.\n")
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    set(deps "")
    set(props INTERFACE_LINK_LIBRARIES)
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      list(APPEND props LINK_LIBRARIES)
    endif()
    foreach(prop IN LISTS props)
      get_target_property(d ${t} ${prop})
      if(d)
        list(APPEND deps ${d})
      endif()
    endforeach()
    # Generator expressions ($<LINK_ONLY:x>) name their target inside.
    list(TRANSFORM deps REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1")
    list(REMOVE_DUPLICATES deps)
    string(APPEND text "set(NODSIM_LINKS_${t} \"${deps}\")\n")
  endforeach()
  file(WRITE ${file} "${text}")
endfunction()

function(nodsim_find_forbidden_link target forbidden out)
  set(seen "")
  set(queue ${target})
  set(path_${target} ${target})
  while(queue)
    list(POP_FRONT queue current)
    if(current IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${current})
    foreach(dep IN LISTS NODSIM_LINKS_${current})
      if(NOT DEFINED path_${dep})
        set(path_${dep} "${path_${current}} -> ${dep}")
      endif()
      if(dep IN_LIST forbidden)
        set(${out} "${path_${dep}}" PARENT_SCOPE)
        return()
      endif()
      list(APPEND queue ${dep})
    endforeach()
  endwhile()
  set(${out} "" PARENT_SCOPE)
endfunction()
