/* Prints the TUI's key table as the markdown of share/doc/tui.md (between
 * its keys:begin and keys:end markers); keys_doc_test.sh compares them. */
#include <stdio.h>

#include "tui_keys.h"

int main(void)
{
    tui_keys_markdown(stdout);
    return 0;
}
