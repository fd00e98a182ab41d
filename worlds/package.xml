<?xml version="1.0"?>
<package format="2">
  <name>nodsim_worlds</name>
  <version>0.1.0</version>
  <description>Domestic scenes and furniture models for nodsim.</description>
  <maintainer email="nodsim@localhost">nodsim</maintainer>
  <license>Apache-2.0</license>
</package>
