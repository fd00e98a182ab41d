<?xml version="1.0"?>
<package format="2">
  <name>pioneer3dx</name>
  <version>0.1.0</version>
  <description>Pioneer 3-DX base with a nodding SICK LMS 2xx and a stereo pair, for nodsim.</description>
  <maintainer email="nodsim@localhost">nodsim</maintainer>
  <license>Apache-2.0</license>
</package>
