# The mission state that absorbs changes (filled in by the incremental engine).
