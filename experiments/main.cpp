// walker: the command line of the workbench.
int main() { return 0; }
