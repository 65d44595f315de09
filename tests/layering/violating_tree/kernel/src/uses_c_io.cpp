// Negative control for layering.include_rules: the kernel does no I/O, reads no clock, starts no thread, in C
// either.
#include <cstdio>
#include <stdio.h>
#include <time.h>
#include <pthread.h>
#include <unistd.h>
#include <sys/time.h>
