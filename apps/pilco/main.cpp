#include <cstdio>
int main() { std::puts("pilco"); return 0; }
