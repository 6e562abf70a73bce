# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
# The paths of saccade.pc (cmake/saccade.pc.in) from the install directories: relocatable, from
# where the file lies (${pcfiledir}), where they are relative to the prefix, so that
# `cmake --install build --prefix P` works for any P; as they are where they are absolute (a
# distribution's -DCMAKE_INSTALL_LIBDIR=/usr/lib/x86_64-linux-gnu). Sets pc_prefix, pc_libdir and
# pc_includedir in the caller's scope.
function(saccade_pc_paths install_prefix libdir includedir)
  if(IS_ABSOLUTE "${libdir}")
    set(prefix "${install_prefix}")
    set(lib "${libdir}")
  else()
    file(RELATIVE_PATH up "/${libdir}/pkgconfig" "/")
    string(REGEX REPLACE "/$" "" up "${up}")
    set(prefix "\${pcfiledir}/${up}")
    set(lib "\${prefix}/${libdir}")
  endif()
  if(IS_ABSOLUTE "${includedir}")
    set(include "${includedir}")
  else()
    set(include "\${prefix}/${includedir}")
  endif()
  set(pc_prefix "${prefix}" PARENT_SCOPE)
  set(pc_libdir "${lib}" PARENT_SCOPE)
  set(pc_includedir "${include}" PARENT_SCOPE)
endfunction()
