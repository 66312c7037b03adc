// LD_PRELOAD for tests/error_paths.sh: rand() returns 0, so LIGGGHTS 3.8's error functions would
// always take the branch of error_special.h that prints a "tip of the day" from a freed string
// (rand() % 10 + 1 == 1): the test sees that line every time, unless liggghts-fj's own error
// functions (src/error_interpose.cpp) are the ones called. Only LIGGGHTS' error functions and
// Variable::random_seed call rand().
extern "C" int rand(void) { return 0; }
