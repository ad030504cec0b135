// A program of the consumer project that uses no generated model (see CMakeLists.txt).
int main() { return 0; }
