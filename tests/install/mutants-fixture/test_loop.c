#include <stdio.h>

double count_up(double x);

int main(void)
{
    if (count_up(0.0) != 10.0 || count_up(4.0) != 10.0) {
        fprintf(stderr, "test_loop: FAIL\n");
        return 1;
    }
    return 0;
}
