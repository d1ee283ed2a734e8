# SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
# SPDX-License-Identifier: BSD-3-Clause
# GDCM's core library (Debian: libgdcm-dev), without its VTK bridge. Debian's GDCMTargets.cmake
# lists GDCM's command-line tools, which live in another package (libgdcm-tools), and says so
# in a page of STATUS lines; those lines are hidden here. Defines the imported target gdcmMSFF.
if (NOT TARGET gdcmMSFF)
  set(GDCM_SKIP_USE_VTK ON)
  set(_dualvis_log_level "${CMAKE_MESSAGE_LOG_LEVEL}")
  set(CMAKE_MESSAGE_LOG_LEVEL NOTICE)
  find_package(GDCM REQUIRED)
  set(CMAKE_MESSAGE_LOG_LEVEL "${_dualvis_log_level}")
  unset(_dualvis_log_level)
  if (NOT TARGET gdcmMSFF)
    message(FATAL_ERROR "GDCM was found at ${GDCM_DIR} but has no gdcmMSFF target; "
      "install libgdcm-dev")
  endif ()
endif ()
