//! The page's style sheet (inline in every report).

pub const CSS: &str = "\
body{font-family:system-ui,-apple-system,'Segoe UI',Roboto,'DejaVu Sans',sans-serif;margin:0;color:#222;background:#fafafa}\
nav{position:sticky;top:0;background:#263238;padding:6px 16px;z-index:1}\
nav a{color:#eceff1;text-decoration:none;margin-right:18px;font-size:14px}\
nav a:hover{text-decoration:underline}\
main{max-width:1180px;margin:0 auto;padding:8px 16px 40px}\
section{background:#fff;border:1px solid #e0e0e0;border-radius:6px;padding:12px 18px;margin:16px 0}\
h1{font-size:24px;margin:4px 0 8px}\
h2{font-size:19px;margin:2px 0 2px}\
h3{font-size:15px;margin:10px 0 4px}\
p.question{color:#616161;margin:0 0 10px;font-size:14px}\
table{border-collapse:collapse;font-size:14px;margin:6px 0}\
th,td{border-bottom:1px solid #e0e0e0;padding:4px 10px;text-align:right;vertical-align:top}\
th{background:#f5f5f5}\
th:first-child,td:first-child{text-align:left}\
td.text,th.text{text-align:left}\
td.hash{font-family:ui-monospace,'DejaVu Sans Mono',monospace;font-size:12px;text-align:left;word-break:break-all}\
.score{font-size:34px;font-weight:700;margin:4px 0}\
.swatch{display:inline-block;width:12px;height:12px;border-radius:2px;margin:0 4px 0 10px;vertical-align:-1px}\
.legend{font-size:13px;color:#424242;margin:4px 0}\
.panels{display:flex;flex-wrap:wrap;gap:10px}\
.panel{flex:0 0 auto}\
.panel h3{margin:4px 0}\
svg{display:block;max-width:100%;height:auto}\
svg text{font-family:inherit;font-size:12px;fill:#333}\
svg text.tick{text-anchor:middle;fill:#666;font-size:11px}\
svg text.label{font-size:13px}\
ol.goals{columns:4 270px;margin:8px 0;padding-left:28px;font-size:14px}\
ol.goals li{break-inside:avoid;margin:1px 0;white-space:nowrap}\
.empty{color:#9e9e9e;font-style:italic}\
";
