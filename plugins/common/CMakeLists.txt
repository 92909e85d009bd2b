# SPDX-License-Identifier: GPL-3.0-or-later
# Code several plugins share, as static libraries (not plugins themselves).
add_subdirectory(cpu)
add_subdirectory(segmentation)
