// What every store must do, as checks any store's tests run: a restored
// mission is the one stored and snapshots bound the replay, versions only
// grow across a restart, a mission deleted while changes queue behind it
// stays deleted. store_test.cpp runs them on SQLite, pg_store_test.cpp on
// PostgreSQL.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "server/service.hpp"
#include "server/store/store.hpp"

namespace uavroute::test {

using nlohmann::json;

/// Opens the store under test at its place, as a restarted server would.
using StoreOpener = std::function<std::unique_ptr<server::Store>()>;

/// One JSON-RPC call through the request handler: the whole response.
json call(server::Service& s, const std::string& method, const json& params);
/// Three missions with 100 destinations each, some removed and some UAV moves.
void fill(server::Service& s);
/// What a restored mission must equal: its version, its destinations, its
/// certificate (served routes are improved on a time budget).
json essence(server::Service& s, const std::string& name);
/// The essence a restart gives back for a mission of essence `e`: the same
/// state, published as the next version (a restart serves its restored
/// routes under a version of their own, docs/storage.md "Versions").
json restarted(json e);
std::map<std::string, json> restarted(std::map<std::string, json> m);
/// Every mission of a service restarted on the store.
std::map<std::string, json> restart(const StoreOpener& open,
                                    std::vector<server::RestoreReport>* reports = nullptr);

void check_restored_mission_is_stored(const StoreOpener& open);
void check_versions_grow_across_restart(const StoreOpener& open);
void check_deleted_mission_stays_deleted(const StoreOpener& open);

}  // namespace uavroute::test
