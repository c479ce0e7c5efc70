// The real PostgreSQL server the tests run against: the one the test run
// started (ctest's `pg` fixture, tests/server/pg_fixture.sh, whose state
// file $UAVROUTE_TEST_PG_STATE names), or, when a test binary runs on its
// own, one it starts itself the same way and stops at exit.
#pragma once

#include <string>

namespace uavroute::test {

/// The server's URL (its database `uavroute`).
const std::string& pg_server_url();

/// A new empty database on that server, for one test: its URL.
std::string pg_fresh_database(const std::string& tag);

/// Runs one SQL statement (as the superuser) on the database at `url`.
void pg_exec(const std::string& url, const std::string& sql);

}  // namespace uavroute::test
