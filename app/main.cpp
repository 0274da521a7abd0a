#include <cstdio>
int main() { std::puts("bricklayer"); return 0; }
