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
  <artifactId>swim-control</artifactId>
  <name>swim-control</name>
  <description>Torque motors, reference trajectories, PD control, phase sources, characters as data, episodes.</description>

  <dependencies>
    <dependency>
      <groupId>org.swim2d</groupId>
      <artifactId>swim-physics</artifactId>
      <version>${project.version}</version>
    </dependency>
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
    </dependency>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <resources>
      <!-- The checkout's characters/ go into the jar, so a jar copied anywhere has them (CharacterLibrary). -->
      <resource>
        <directory>${project.basedir}/../../characters</directory>
        <targetPath>org/swim2d/characters</targetPath>
      </resource>
      <!-- The shipped paths beside them, so a built-in course's "../paths/course.json" resolves inside the jar. -->
      <resource>
        <directory>${project.basedir}/../../paths</directory>
        <targetPath>org/swim2d/paths</targetPath>
      </resource>
    </resources>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <executions>
          <execution>
            <id>default-testCompile</id>
            <configuration>
              <!-- The tests are compiled into the module; its allocation checks read a thread's allocated bytes
                   (com.sun.management), which the module itself does not need. -->
              <compilerArgs>
                <arg>--add-modules</arg><arg>jdk.management</arg>
                <arg>--add-reads</arg><arg>org.swim2d.control=jdk.management</arg>
              </compilerArgs>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <configuration>
          <!-- Tests load the shipped characters/ folder of the checkout. -->
          <systemPropertyVariables>
            <swim2d.root>${swim2d.root}</swim2d.root>
          </systemPropertyVariables>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>
