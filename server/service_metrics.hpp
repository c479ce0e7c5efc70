// What the service counts into the process's metrics registry (served by
// `uavrouted --metrics`, docs/operations.md): requests, errors by code,
// latency by method, store commit and restore times. One instance, made on
// first use; every reference stays valid for the process's life.
#pragma once

#include "server/metrics.hpp"

namespace uavroute::server {

struct ServiceMetrics {
  metrics::Counter& requests;
  metrics::CounterFamily& errors;      // by JSON-RPC code
  metrics::HistogramFamily& latency;   // seconds, by method
  metrics::Histogram& store_commit;    // seconds per append (create, change)
  metrics::Histogram& store_snapshot;  // seconds per snapshot written
  metrics::Histogram& restore;         // seconds per mission restored
  metrics::Counter& restore_failures;  // missions left unavailable
  metrics::Counter& changes;           // changes applied

  static ServiceMetrics& get() {
    auto& r = metrics::default_registry();
    static ServiceMetrics m{
        r.counter("uavroute_requests_total", "Requests answered (batch members count one each)."),
        r.counter_family("uavroute_request_errors_total", "Error answers, by JSON-RPC code.",
                         "code"),
        r.histogram_family("uavroute_request_seconds", "Time to answer a request, by method.",
                           "method", metrics::latency_buckets()),
        r.histogram("uavroute_store_commit_seconds",
                    "Time to commit one change to the store (durable unless --no-fsync).",
                    metrics::exponential_buckets(1e-5, 2.0, 20)),
        r.histogram("uavroute_store_snapshot_seconds", "Time to write one mission snapshot.",
                    metrics::exponential_buckets(1e-4, 2.0, 20)),
        r.histogram("uavroute_restore_seconds", "Time to restore one mission at start.",
                    metrics::exponential_buckets(1e-4, 2.0, 22)),
        r.counter("uavroute_restore_failures_total",
                  "Missions left unavailable because their log could not be replayed."),
        r.counter("uavroute_changes_total", "Changes applied to missions."),
    };
    return m;
  }
};

}  // namespace uavroute::server
