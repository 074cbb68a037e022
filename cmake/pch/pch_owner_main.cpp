// The translation unit of the executables' precompiled-header owner (cmake/OrchardOptions.cmake):
// an executable, so its PCH is built position-independent for executables (-fPIE) as theirs
// are; it is never run or installed.
int main() { return 0; }
