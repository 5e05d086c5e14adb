/* The library's own version, for programs that compare it at run time with
 * the FU_VERSION_* macros they were compiled with (furuta/version.h). */
#include "furuta/version.h"

const char *fu_version(void)
{
    return FU_VERSION_STRING;
}

int fu_abi_version(void)
{
    return FU_ABI_VERSION;
}
