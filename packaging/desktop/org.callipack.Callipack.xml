<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!-- The .callipack project file (docs/project-format.md) for shared-mime-info. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-callipack">
    <comment>Callipack project</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="application-x-generic"/>
    <glob pattern="*.callipack"/>
    <!-- Callipack writes indented JSON with sorted keys, so every saved project starts with its
         "candidates" object; hand-written files are still recognised by their name. -->
    <magic priority="60">
      <match type="string" offset="0" value="{\n    &quot;candidates&quot;: {"/>
    </magic>
  </mime-type>
</mime-info>
