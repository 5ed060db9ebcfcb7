<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.swim2d</groupId>
    <artifactId>swim2d-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
    <relativePath>../../pom.xml</relativePath>
  </parent>
  <artifactId>swim2d-dist</artifactId>
  <name>swim2d-dist</name>
  <description>The download: dist/swim2d-VERSION.zip (and .tar.gz) with both jars, characters/, params/, the docs and bin/
    launchers, and the integration test that unpacks it outside the checkout and runs it.</description>

  <properties>
    <swim2d.zip>${swim2d.root}/dist/swim2d-${project.version}.zip</swim2d.zip>
    <swim2d.tgz>${swim2d.root}/dist/swim2d-${project.version}.tar.gz</swim2d.tgz>
  </properties>

  <dependencies>
    <!-- Both jars are built (package phase of their modules) before this module packages them. -->
    <dependency>
      <groupId>org.swim2d</groupId>
      <artifactId>swim-optimize</artifactId>
      <version>${project.version}</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.swim2d</groupId>
      <artifactId>swim-gui</artifactId>
      <version>${project.version}</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <plugins>
      <plugin>
        <!-- This module has no classes of its own: no empty jar. -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <configuration><skipIfEmpty>true</skipIfEmpty></configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-enforcer-plugin</artifactId>
        <executions>
          <execution>
            <!-- An archive without its jars must not be built: a fileSet would silently skip them. -->
            <id>jars-exist</id>
            <phase>package</phase>
            <goals><goal>enforce</goal></goals>
            <configuration>
              <rules>
                <requireFilesExist>
                  <files>
                    <file>${swim2d.root}/dist/swim-optimize.jar</file>
                    <file>${swim2d.root}/dist/swim-gui.jar</file>
                  </files>
                </requireFilesExist>
              </rules>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-assembly-plugin</artifactId>
        <executions>
          <execution>
            <id>dist</id>
            <phase>package</phase>
            <goals><goal>single</goal></goals>
            <configuration>
              <descriptors><descriptor>src/assembly/dist.xml</descriptor></descriptors>
              <finalName>swim2d-${project.version}</finalName>
              <appendAssemblyId>false</appendAssemblyId>
              <outputDirectory>${swim2d.root}/dist</outputDirectory>
              <attach>false</attach>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <!-- DistributionIT runs at integration-test, after the archive exists (mvn verify). -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-failsafe-plugin</artifactId>
        <executions>
          <execution>
            <goals>
              <goal>integration-test</goal>
              <goal>verify</goal>
            </goals>
          </execution>
        </executions>
        <configuration>
          <systemPropertyVariables>
            <swim2d.root>${swim2d.root}</swim2d.root>
            <swim2d.zip>${swim2d.zip}</swim2d.zip>
            <swim2d.tgz>${swim2d.tgz}</swim2d.tgz>
            <swim2d.version>${project.version}</swim2d.version>
            <java.awt.headless>true</java.awt.headless>
          </systemPropertyVariables>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>
