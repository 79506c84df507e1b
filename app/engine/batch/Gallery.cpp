#include "batch/Gallery.h"

#include "io/AtomicFile.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>

using json = nlohmann::ordered_json;

namespace zm {

namespace {
json numberOrNull(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json cardData(const PairRecord& r) {
    const bool done = r.status == PairRecord::Status::Done;
    const DesignQuality& q = r.quality;
    json j = {{"name", r.pair.name()},
              {"base", r.pair.baseName},
              {"animal", r.pair.animalName},
              {"status", toString(r.status)},
              {"error", r.error},
              {"kernelScore", numberOrNull(r.pair.kernelScore)},
              {"seconds", r.status == PairRecord::Status::Pending ? json(nullptr) : json(r.seconds)},
              {"picture", done ? json(r.picture) : json(nullptr)},
              {"mesh", done ? json(r.mesh) : json(nullptr)},
              {"report", done ? json(r.report) : json(nullptr)},
              {"log", r.log}};
    for (const GalleryKey& k : galleryKeys())
        if (k.id != "name" && k.id != "kernelScore" && k.id != "seconds") j[k.id] = numberOrNull(galleryFigure(r, k.id));
    j["stands"] = done && q.stands;
    j["closed"] = done && q.closed;
    j["manifold"] = done && q.manifold;
    return j;
}

/// JSON safe inside <script>: no "</" can end the element.
std::string scriptSafe(std::string s) {
    for (std::size_t at = 0; (at = s.find("</", at)) != std::string::npos; at += 3) s.replace(at, 2, "<\\/");
    return s;
}

std::string htmlEscaped(const std::string& s) {
    std::string o;
    for (char c : s) {
        switch (c) {
            case '&': o += "&amp;"; break;
            case '<': o += "&lt;"; break;
            case '>': o += "&gt;"; break;
            case '"': o += "&quot;"; break;
            default: o += c;
        }
    }
    return o;
}

const char* kStyle = R"(body{font:14px system-ui,sans-serif;margin:16px;background:#f4f3f0;color:#222}
h1{font-size:20px;margin:0 0 4px}#summary{color:#555;margin-bottom:10px}
#controls{margin-bottom:12px}#controls label{margin-right:12px}
#grid{display:grid;grid-template-columns:repeat(auto-fill,minmax(240px,1fr));gap:12px}
.card{background:#fff;border:3px solid #bbb;border-radius:6px;padding:6px}
.card.done{border-color:#3c9f4b}.card.failed{border-color:#cd372d}.card.pending{border-color:#999}
.card img{width:100%;height:auto;display:block;background:#eee}.card h2{font-size:14px;margin:4px 0}
.card table{font-size:12px;border-collapse:collapse;width:100%}.card td{padding:0 4px 0 0}
.card td.v{text-align:right;font-variant-numeric:tabular-nums}.error{color:#cd372d;font-size:12px;white-space:pre-wrap}
.links a{margin-right:8px;font-size:12px}.sorted{font-weight:bold})";

const char* kScript = R"JS(
(function(){
var rows=DATA.pairs, keys=DATA.keys, grid=document.getElementById('grid');
var sel=document.getElementById('sort'), dirSel=document.getElementById('dir');
keys.forEach(function(k){var o=document.createElement('option');o.value=k.id;o.textContent=k.label;sel.appendChild(o);});
function fmt(v){if(v===null||v===undefined)return '–';if(typeof v==='boolean')return v?'yes':'no';
  if(typeof v!=='number'||Number.isInteger(v))return String(v);var a=Math.abs(v);return a!==0&&(a<0.001||a>=1e5)?v.toExponential(3):v.toFixed(3);}
function cell(tr,text,cls){var td=document.createElement('td');td.textContent=text;if(cls)td.className=cls;tr.appendChild(td);}
function link(parent,href,text){if(!href)return;var a=document.createElement('a');a.href=href;a.textContent=text;parent.appendChild(a);}
var pending=0, loaded=0, failed=0;
function settle(){if(pending===0){document.body.dataset.imagesLoaded=loaded;document.body.dataset.imagesFailed=failed;}}
function card(r){
  var d=document.createElement('div');d.className='card '+r.status;d.dataset.name=r.name;
  if(r.picture){var img=document.createElement('img');img.alt=r.name;pending++;
    img.onload=function(){loaded++;pending--;settle();};img.onerror=function(){failed++;pending--;settle();};
    img.src=r.picture;var a=document.createElement('a');a.href=r.mesh;a.appendChild(img);d.appendChild(a);}
  var h=document.createElement('h2');h.textContent=r.base+' + '+r.animal;d.appendChild(h);
  if(r.status!=='done'){var e=document.createElement('div');e.className='error';
    e.textContent=r.status+(r.error?': '+r.error:'');d.appendChild(e);}
  var t=document.createElement('table');
  keys.forEach(function(k){if(k.id==='name')return;var tr=document.createElement('tr');tr.dataset.key=k.id;
    cell(tr,k.label,k.id===sel.value?'sorted':'');cell(tr,fmt(r[k.id]),'v');t.appendChild(tr);});
  var tr=document.createElement('tr');cell(tr,'stands, closed, manifold');
  cell(tr,r.status==='done'?[r.stands,r.closed,r.manifold].map(fmt).join(', '):'–','v');t.appendChild(tr);
  d.appendChild(t);
  var l=document.createElement('div');l.className='links';link(l,r.mesh,'mesh');link(l,r.report,'report');link(l,r.log,'log');
  d.appendChild(l);return d;}
function keyOf(id){for(var i=0;i<keys.length;i++)if(keys[i].id===id)return keys[i];return keys[0];}
function render(){
  var k=keyOf(sel.value), asc=dirSel.value==='asc';
  var order=rows.slice().sort(function(a,b){
    var x=a[k.id],y=b[k.id],nx=(x===null||x===undefined),ny=(y===null||y===undefined);
    if(nx!==ny)return nx?1:-1;
    if(!nx&&x!==y){if(typeof x==='string')return asc?(x<y?-1:1):(x<y?1:-1);return asc?x-y:y-x;}
    return a.name<b.name?-1:(a.name>b.name?1:0);});
  grid.textContent='';pending=0;loaded=0;failed=0;
  order.forEach(function(r){grid.appendChild(card(r));});
  document.body.dataset.sorted=k.id;document.body.dataset.direction=asc?'asc':'desc';settle();
  try{history.replaceState(null,'','#sort='+k.id+'&dir='+(asc?'asc':'desc'));}catch(e){}}
function fromHash(){var h={};location.hash.replace(/^#/,'').split('&').forEach(function(p){var kv=p.split('=');if(kv[0])h[kv[0]]=decodeURIComponent(kv[1]||'');});
  var k=keyOf(h.sort||DATA.defaultSort);sel.value=k.id;dirSel.value=h.dir==='asc'||h.dir==='desc'?h.dir:(k.ascending?'asc':'desc');}
sel.onchange=function(){dirSel.value=keyOf(sel.value).ascending?'asc':'desc';render();};
dirSel.onchange=render;
fromHash();render();
})();
)JS";
}  // namespace

double galleryFigure(const PairRecord& r, const std::string& id) {
    const double none = std::nan("");
    if (id == "kernelScore") return r.pair.kernelScore;
    if (id == "seconds") return r.status == PairRecord::Status::Pending ? none : r.seconds;
    if (r.status != PairRecord::Status::Done) return none;
    const DesignQuality& q = r.quality;
    if (id == "energy") return r.energy;
    if (id == "animalKept") return q.animalKept;
    if (id == "salientKept") return q.salientKept;
    if (id == "coincidence") return q.coincidence;
    if (id == "intrusion") return q.intrusion;
    if (id == "standMarginRelative") return q.standMarginRelative;
    if (id == "normalDeviationP90Degrees") return q.normalDeviationP90Degrees;
    if (id == "newSurfaceFraction") return q.newSurfaceFraction;
    if (id == "pieces") return q.pieces;
    return none;
}

const std::vector<GalleryKey>& galleryKeys() {
    static const std::vector<GalleryKey> keys = {
        {"kernelScore", "kernel score", false},
        {"energy", "energy E", true},
        {"animalKept", "animal kept", false},
        {"salientKept", "salient kept", false},
        {"coincidence", "coincidence", false},
        {"intrusion", "intrusion", true},
        {"standMarginRelative", "stand margin", false},
        {"normalDeviationP90Degrees", "normal dev. p90 (°)", true},
        {"newSurfaceFraction", "new surface", true},
        {"pieces", "pieces", true},
        {"seconds", "seconds", true},
        {"name", "name", true},
    };
    return keys;
}

std::string galleryHtml(const BatchManifest& m, const std::string& title) {
    json data;
    data["pairs"] = json::array();
    for (const PairRecord& r : m.records) data["pairs"].push_back(cardData(r));
    data["keys"] = json::array();
    for (const GalleryKey& k : galleryKeys()) data["keys"].push_back({{"id", k.id}, {"label", k.label}, {"ascending", k.ascending}});
    data["defaultSort"] = "kernelScore";
    const std::string summary = std::to_string(m.records.size()) + " pairs: " +
                                std::to_string(m.count(PairRecord::Status::Done)) + " done, " +
                                std::to_string(m.count(PairRecord::Status::Failed)) + " failed, " +
                                std::to_string(m.count(PairRecord::Status::Pending)) + " pending";
    std::string h;
    h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" + htmlEscaped(title) + "</title>\n";
    h += "<style>" + std::string(kStyle) + "</style></head>\n<body>\n";
    h += "<h1>" + htmlEscaped(title) + "</h1>\n<div id=\"summary\">" + htmlEscaped(summary) + " — " +
         htmlEscaped(m.source) + " · <a href=\"batch.json\">batch.json</a> · <a href=\"batch.csv\">batch.csv</a>" +
         " · <a href=\"contact-sheet.png\">contact sheet</a></div>\n";
    h += "<div id=\"controls\"><label>sort by <select id=\"sort\"></select></label>"
         "<label><select id=\"dir\"><option value=\"desc\">high first</option><option value=\"asc\">low first</option>"
         "</select></label></div>\n<div id=\"grid\"></div>\n";
    h += "<script>var DATA=" + scriptSafe(data.dump()) + ";</script>\n<script>" + std::string(kScript) + "</script>\n";
    h += "</body></html>\n";
    return h;
}

void writeGallery(const std::string& outDir, const BatchManifest& m, const std::string& title) {
    const std::string html = galleryHtml(m, title);
    writeFileAtomically((std::filesystem::path(outDir) / "index.html").string(), [&](std::ostream& o) { o << html; });
}

}  // namespace zm
