// Placeholder entry point, replaced by the command-line program proper.
#include <hatp/hatp.hpp>
int main() { return 0; }
