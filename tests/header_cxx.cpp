/* The same file as C++ (-std=c++98 -pedantic -Werror): the header is valid C++ too. */
#include "header_c89.c"
