@echo off
rem swim-optimize: runs lib\swim-optimize.jar of this unpacked distribution, from any folder.
rem Java 17 or newer: %JAVA_HOME%\bin\java.exe if JAVA_HOME is set, else java on the PATH; JAVA_OPTS go to java.
rem SWIM2D_HOME (default: this distribution) is where characters\ and params\ are looked for after the working
rem directory's (README.md).
setlocal
for %%I in ("%~dp0..") do set "SWIM2D_DIST=%%~fI"
if not defined SWIM2D_HOME set "SWIM2D_HOME=%SWIM2D_DIST%"
set "JAVA_EXE=java"
if defined JAVA_HOME set "JAVA_EXE=%JAVA_HOME%\bin\java.exe"
"%JAVA_EXE%" %JAVA_OPTS% -jar "%SWIM2D_DIST%\lib\swim-optimize.jar" %*
exit /b %ERRORLEVEL%
