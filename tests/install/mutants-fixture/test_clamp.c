#include <stdio.h>

int clamp(int x, int lo, int hi);
int check(int a, int b);
int pick(int k);

int main(void)
{
    int bad = 0;
    bad |= clamp(5, 0, 10) != 5 || clamp(-3, 0, 10) != 0 ||
           clamp(0, 0, 10) != 0 || clamp(12, 0, 10) != 10;
    bad |= check(2, 2) != 0 || check(2, 3) != -1 || check(0, 0) != -1;
    bad |= pick(0) != 5 || pick(1) != 7 || pick(2) != 9;
    if (bad)
        fprintf(stderr, "test_clamp: FAIL\n");
    return bad;
}
