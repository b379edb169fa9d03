// A shared library by libedit's name (libedit.so.2) that is not libedit: it defines none of the
// readline functions. With its directory first on LD_LIBRARY_PATH, `hatp repl` on a terminal
// finds this library instead of libedit, cannot resolve the line editor, and must read plain
// lines (repl_test.cpp).
extern "C" int hatp_not_libedit() { return 0; }
