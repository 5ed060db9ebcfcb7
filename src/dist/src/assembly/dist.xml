<?xml version="1.0" encoding="UTF-8"?>
<!-- dist/swim2d-VERSION.zip and .tar.gz, the same files: unpack anywhere, run bin/swim-optimize or bin/swim-gui
     from any folder. -->
<assembly xmlns="http://maven.apache.org/ASSEMBLY/2.2.0"
          xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
          xsi:schemaLocation="http://maven.apache.org/ASSEMBLY/2.2.0 https://maven.apache.org/xsd/assembly-2.2.0.xsd">
  <id>dist</id>
  <formats><format>zip</format><format>tar.gz</format></formats>
  <includeBaseDirectory>true</includeBaseDirectory>
  <baseDirectory>swim2d-${project.version}</baseDirectory>
  <files>
    <file>
      <source>${swim2d.root}/dist/swim-optimize.jar</source>
      <outputDirectory>lib</outputDirectory>
    </file>
    <file>
      <source>${swim2d.root}/dist/swim-gui.jar</source>
      <outputDirectory>lib</outputDirectory>
    </file>
    <file>
      <source>src/README.md</source>
      <outputDirectory>.</outputDirectory>
    </file>
  </files>
  <fileSets>
    <fileSet>
      <directory>src/bin</directory>
      <outputDirectory>bin</outputDirectory>
      <includes><include>swim-optimize</include><include>swim-gui</include></includes>
      <fileMode>0755</fileMode>
      <lineEnding>unix</lineEnding>
    </fileSet>
    <fileSet>
      <directory>src/bin</directory>
      <outputDirectory>bin</outputDirectory>
      <includes><include>*.cmd</include></includes>
      <lineEnding>dos</lineEnding>
    </fileSet>
    <fileSet>
      <directory>src/lib</directory>
      <outputDirectory>lib</outputDirectory>
      <includes><include>launch.sh</include></includes>
      <lineEnding>unix</lineEnding>
    </fileSet>
    <fileSet>
      <directory>${swim2d.root}/characters</directory>
      <outputDirectory>characters</outputDirectory>
    </fileSet>
    <fileSet>
      <directory>${swim2d.root}/params</directory>
      <outputDirectory>params</outputDirectory>
    </fileSet>
    <fileSet>
      <directory>${swim2d.root}/docs</directory>
      <outputDirectory>docs</outputDirectory>
    </fileSet>
  </fileSets>
</assembly>
