// The one list of bplbm's LIGGGHTS styles: style name, class, one-line description.
// A new style adds its header and one line here; registration and `bplbm -h` follow.
#ifndef BPLBM_STYLES_H
#define BPLBM_STYLES_H

#define BPLBM_STYLES

#endif
