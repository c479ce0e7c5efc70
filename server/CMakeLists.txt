# uavrouted (filled in by the server).
