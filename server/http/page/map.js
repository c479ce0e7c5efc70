// uavroute's live map: every mission of the server over one WebSocket; the
// selected one drawn with Leaflet (routes along their arcs, UAVs on their
// headings, homes, destinations, unassigned destinations) and its figures
// beside it. Planar missions use Leaflet's plain CRS in metres, geographic
// ones Web Mercator (with a base map only when the server names a tile URL).
// The WebSocket reconnects by itself; the server then sends everything again.
"use strict";

(function () {
  const palette = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                   "#17becf", "#8c564b", "#e377c2", "#bcbd22", "#7f7f7f"];
  const params = new URLSearchParams(location.search);
  const token = params.get("token");
  const missions = new Map();  // name → latest view
  let list = [];               // the server's mission list
  let selected = params.get("mission");
  let tiles = null;
  let map = null, mapKind = null, mapMission = null, layers = null;
  let socket = null, connected = false, attempts = 0;

  const el = (id) => document.getElementById(id);
  const fmt = (v, unit) => (v === null || v === undefined) ? "–"
      : Number(v).toLocaleString("en", {maximumFractionDigits: 1}) + (unit || "");

  // [east, north] of the view → Leaflet's [lat, lng], and back.
  const toLatLng = (v, c) => v.frame === "wgs84" ? [c[1], c[0]] : [c[1], c[0]];
  const fromLatLng = (ll) => [ll.lng, ll.lat];

  function setStatus(state, text) {
    el("status").dataset.state = state;
    el("status").textContent = text;
  }

  function ensureMap(v) {
    const kind = v.frame === "wgs84" ? "wgs84" : "plane";
    if (map && kind === mapKind && v.mission === mapMission) return false;
    if (map) map.remove();
    map = L.map("map", {crs: kind === "wgs84" ? L.CRS.EPSG3857 : L.CRS.Simple,
                        minZoom: -20, maxZoom: 22, zoomSnap: 0.25});
    if (kind === "wgs84" && tiles) {
      L.tileLayer(tiles, {maxZoom: 19, attribution: "base map: " + new URL(tiles, location).host})
          .addTo(map);
    }
    L.control.scale({metric: true, imperial: false}).addTo(map);
    const readout = L.control({position: "bottomright"});
    readout.onAdd = () => L.DomUtil.create("div", "leaflet-bar readout");
    readout.addTo(map);
    map.on("mousemove", (e) => {
      readout.getContainer().textContent = kind === "wgs84"
          ? e.latlng.lat.toFixed(5) + "°, " + e.latlng.lng.toFixed(5) + "°"
          : "x " + e.latlng.lng.toFixed(0) + " m, y " + e.latlng.lat.toFixed(0) + " m";
    });
    layers = L.layerGroup().addTo(map);
    mapKind = kind;
    mapMission = v.mission;
    return true;
  }

  function uavIcon(colour, degrees) {
    return L.divIcon({
      className: "uav-icon", iconSize: [20, 20], iconAnchor: [10, 10],
      html: '<svg width="20" height="20" viewBox="-10 -10 20 20"><path d="M0,-9L6,7L0,3L-6,7Z" ' +
            'fill="' + colour + '" stroke="#fff" stroke-width="1" transform="rotate(' + degrees +
            ')"/></svg>'});
  }

  function draw(v) {
    const fresh = ensureMap(v);
    layers.clearLayers();
    const colour = new Map(v.uavs.map((u, i) => [u.id, palette[i % palette.length]]));
    const drawn = {routes: [], uavs: [], destinations: 0, unassigned: 0};
    const bounds = [];
    for (const r of v.routes) {
      const line = L.polyline(r.line.map((c) => toLatLng(v, c)),
                              {color: colour.get(r.uav) || "#333", weight: 3});
      line.uav = r.uav;
      line.addTo(layers);
      drawn.routes.push(line);
      r.line.forEach((c) => bounds.push(toLatLng(v, c)));
    }
    for (const d of v.destinations) {
      const unassigned = !d.uav;
      L.circleMarker(toLatLng(v, d.at), {
        radius: unassigned ? 6 : 4, color: unassigned ? "#888" : colour.get(d.uav),
        fillOpacity: unassigned ? 0 : 0.9, dashArray: unassigned ? "2 3" : null, weight: 2})
          .bindTooltip(d.id + (unassigned ? " (unassigned)" : " · " + d.uav + " #" + d.order))
          .addTo(layers);
      unassigned ? drawn.unassigned++ : drawn.destinations++;
      bounds.push(toLatLng(v, d.at));
    }
    for (const u of v.uavs) {
      const c = colour.get(u.id);
      L.circleMarker(toLatLng(v, u.home), {radius: 5, color: c, weight: 2, fillOpacity: 0})
          .bindTooltip(u.id + " home").addTo(layers);
      // Degrees clockwise from north on the screen (planar headings are radians from +x).
      const deg = v.frame === "wgs84" ? u.heading : 90 - u.heading * 180 / Math.PI;
      const m = L.marker(toLatLng(v, u.at), {icon: uavIcon(c, deg)})
          .bindTooltip(u.id, {permanent: true, direction: "right", offset: [8, 0]}).addTo(layers);
      m.uav = u.id;
      drawn.uavs.push(m);
      bounds.push(toLatLng(v, u.at));
    }
    if (fresh && bounds.length) map.fitBounds(bounds, {padding: [30, 30]});
    else if (fresh) map.setView([0, 0], 0);
    layers.drawn = drawn;
    figures(v);
  }

  function figures(v) {
    el("mission").textContent = v.mission;
    el("version").textContent = v.version;
    el("cost").textContent = fmt(v.cost, " m");
    el("bound").textContent = fmt(v.lower_bound, " m");
    el("gap").textContent = v.lower_bound > 0 ? fmt((v.cost / v.lower_bound - 1) * 100, "%") : "–";
    el("unassigned").textContent = v.unassigned.length;
    const body = el("uavs").querySelector("tbody");
    body.innerHTML = "";
    for (const r of v.routes) {
      const tr = body.insertRow();
      tr.insertCell().textContent = r.uav;
      tr.insertCell().textContent = r.sequence.length;
      tr.insertCell().textContent = fmt(r.length, " m");
    }
  }

  function showList() {
    const ul = el("missions");
    ul.innerHTML = "";
    for (const m of list) {
      const li = document.createElement("li");
      li.textContent = m.mission + (m.state === "live" ? "  v" + m.version : "  (" + m.state + ")");
      li.dataset.mission = m.mission;
      if (m.mission === selected) li.className = "selected";
      li.onclick = () => { selected = m.mission; showList(); if (missions.has(selected)) draw(missions.get(selected)); };
      ul.appendChild(li);
    }
  }

  function receive(msg) {
    if (msg.type === "hello") {
      tiles = msg.tiles || null;
    } else if (msg.type === "missions") {
      list = msg.missions;
      if (!selected || !list.some((m) => m.mission === selected)) {
        selected = list.length ? list[0].mission : null;
      }
      showList();
      if (selected && missions.has(selected)) draw(missions.get(selected));
    } else if (msg.type === "mission") {
      missions.set(msg.mission, msg);
      if (!selected) selected = msg.mission;
      if (msg.mission === selected) draw(msg);
    } else if (msg.type === "removed") {
      missions.delete(msg.mission);
    }
  }

  function connect() {
    const base = location.pathname.replace(/[^/]*$/, "");
    const url = (location.protocol === "https:" ? "wss://" : "ws://") + location.host + base +
                "ws" + (token ? "?token=" + encodeURIComponent(token) : "");
    socket = new WebSocket(url);
    socket.onopen = () => { connected = true; attempts = 0; setStatus("live", "live"); };
    socket.onmessage = (e) => receive(JSON.parse(e.data));
    socket.onclose = () => {
      connected = false;
      attempts++;
      const wait = Math.min(5000, 250 * attempts);
      setStatus("reconnecting", "server away: reconnecting (" + attempts + ")");
      setTimeout(connect, wait);
    };
  }

  // What the page shows, read back from what is drawn (for tests and scripts).
  window.uavmap = {
    state() {
      const v = selected ? missions.get(selected) : null;
      const d = layers && layers.drawn;
      return {
        connected, selected, missions: list.map((m) => m.mission),
        version: v ? v.version : null,
        figures: {version: el("version").textContent, cost: el("cost").textContent,
                  bound: el("bound").textContent, gap: el("gap").textContent},
        routes: d ? d.routes.map((l) => ({uav: l.uav, points: l.getLatLngs().map(fromLatLng)})) : [],
        uavs: d ? d.uavs.map((m) => ({id: m.uav, at: fromLatLng(m.getLatLng())})) : [],
        destinations: d ? d.destinations : 0, unassigned: d ? d.unassigned : 0,
      };
    },
  };
  connect();
})();
