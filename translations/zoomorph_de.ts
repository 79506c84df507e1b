<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>AcceptSuggestionCommand</name>
    <message>
        <source>Accept the suggested annotation of %1</source>
        <translation>Vorgeschlagene Annotation von %1 übernehmen</translation>
    </message>
    <message>
        <source>Discard the suggested annotation of %1</source>
        <translation>Vorgeschlagene Annotation von %1 verwerfen</translation>
    </message>
</context>
<context>
    <name>AddShapeCommand</name>
    <message>
        <source>Open %1</source>
        <translation>%1 öffnen</translation>
    </message>
</context>
<context>
    <name>AnimalsPanel</name>
    <message>
        <source>Several animals (Fig. 19a)</source>
        <translation>Mehrere Tiere (Abb. 19a)</translation>
    </message>
    <message>
        <source>Further animals are designed after the animal, one after the other, each against the base as the earlier ones left it.</source>
        <translation>Weitere Tiere werden nach dem Tier nacheinander entworfen, jedes gegen die Basis, wie die früheren sie hinterlassen haben.</translation>
    </message>
    <message>
        <source>The animals designed after the document&apos;s animal, in this order</source>
        <translation>Die nach dem Tier des Dokuments entworfenen Tiere, in dieser Reihenfolge</translation>
    </message>
    <message>
        <source>Add animal…</source>
        <translation>Tier hinzufügen…</translation>
    </message>
    <message>
        <source>Add a further animal from the project or the default library</source>
        <translation>Ein weiteres Tier aus dem Projekt oder der Standardbibliothek hinzufügen</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>Remove the selected further animal from the design</source>
        <translation>Das ausgewählte weitere Tier aus dem Entwurf entfernen</translation>
    </message>
    <message>
        <source>no such shape in the project</source>
        <translation>keine solche Form im Projekt</translation>
    </message>
    <message>
        <source>%1 has no deformer (it is not an animal)</source>
        <translation>%1 hat keinen Deformierer (es ist kein Tier)</translation>
    </message>
    <message>
        <source>%1 is the design&apos;s animal already</source>
        <translation>%1 ist bereits das Tier des Entwurfs</translation>
    </message>
    <message>
        <source>%1 is in the list already</source>
        <translation>%1 steht bereits in der Liste</translation>
    </message>
    <message>
        <source>Add animal: %1.</source>
        <translation>Tier hinzufügen: %1.</translation>
    </message>
    <message>
        <source>Add animal %1</source>
        <translation>Tier %1 hinzufügen</translation>
    </message>
    <message>
        <source>Add animal: %1</source>
        <translation>Tier hinzufügen: %1</translation>
    </message>
    <message>
        <source>Add animal: %1 is not an animal.</source>
        <translation>Tier hinzufügen: %1 ist kein Tier.</translation>
    </message>
    <message>
        <source>Remove animal %1</source>
        <translation>Tier %1 entfernen</translation>
    </message>
    <message>
        <source>%1 (in the project)</source>
        <translation>%1 (im Projekt)</translation>
    </message>
    <message>
        <source>From the library</source>
        <translation>Aus der Bibliothek</translation>
    </message>
    <message>
        <source>No other animal available</source>
        <translation>Kein anderes Tier verfügbar</translation>
    </message>
    <message>
        <source>%1 (closed: skipped)</source>
        <translation>%1 (geschlossen: übersprungen)</translation>
    </message>
    <message>
        <source>The result has one animal (%1).</source>
        <translation>Das Ergebnis hat ein Tier (%1).</translation>
    </message>
    <message>
        <source>%1. %2: E %3 → %4 after %5 generations; %6</source>
        <translation>%1. %2: E %3 → %4 nach %5 Generationen; %6</translation>
    </message>
    <message numerus="yes">
        <source>The result has %n animal(s):</source>
        <translation>
            <numerusform>Das Ergebnis hat %n Tier:</numerusform>
            <numerusform>Das Ergebnis hat %n Tiere:</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>DesignDock</name>
    <message>
        <source>Design</source>
        <translation>Entwurf</translation>
    </message>
    <message>
        <source>Energy weights w (Eq. 2)</source>
        <translation>Energiegewichte w (Gl. 2)</translation>
    </message>
    <message>
        <source>Evaluate</source>
        <translation>Auswerten</translation>
    </message>
    <message>
        <source>Faces of the decimated proxies the energy is computed on (both shapes)</source>
        <translation>Flächen der vereinfachten Stellvertreter, auf denen die Energie berechnet wird (beide Formen)</translation>
    </message>
    <message>
        <source>Proxy faces:</source>
        <translation>Stellvertreter-Flächen:</translation>
    </message>
    <message>
        <source>Evaluate energy</source>
        <translation>Energie auswerten</translation>
    </message>
    <message>
        <source>Compute every energy term for the animal at rest on the base (Ctrl+E)</source>
        <translation>Jeden Energieterm für das Tier in Ruhelage auf der Basis berechnen (Strg+E)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Term</source>
        <translation>Term</translation>
    </message>
    <message>
        <source>E_t</source>
        <translation>E_t</translation>
    </message>
    <message>
        <source>w</source>
        <translation>w</translation>
    </message>
    <message>
        <source>w · E_t</source>
        <translation>w · E_t</translation>
    </message>
    <message>
        <source>Design (search, refine, merge)</source>
        <translation>Entwurf (suchen, verfeinern, verschmelzen)</translation>
    </message>
    <message>
        <source>CMA-ES refinement generations at most (it also stops when the energy stalls)</source>
        <translation>Höchstens so viele Generationen der CMA-ES-Verfeinerung (sie endet auch, wenn die Energie stagniert)</translation>
    </message>
    <message>
        <source>Generations:</source>
        <translation>Generationen:</translation>
    </message>
    <message>
        <source>Random seed of the refinement: the same seed gives the same design</source>
        <translation>Zufallsstartwert der Verfeinerung: derselbe Startwert ergibt denselben Entwurf</translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation>Startwert:</translation>
    </message>
    <message>
        <source>Run design</source>
        <translation>Entwurf starten</translation>
    </message>
    <message>
        <source>Search a placement, refine it and merge the animal into the base (Ctrl+R)</source>
        <translation>Eine Platzierung suchen, sie verfeinern und das Tier mit der Basis verschmelzen (Strg+R)</translation>
    </message>
    <message>
        <source>Choose a base and an animal in the Library to evaluate the energy.</source>
        <translation>Wählen Sie in der Bibliothek eine Basis und ein Tier, um die Energie auszuwerten.</translation>
    </message>
    <message>
        <source>Ready: %1 and %2.</source>
        <translation>Bereit: %1 und %2.</translation>
    </message>
    <message>
        <source>Choose a base and an animal first.</source>
        <translation>Wählen Sie zuerst eine Basis und ein Tier.</translation>
    </message>
    <message>
        <source>Evaluate energy: choose a base and an animal first.</source>
        <translation>Energie auswerten: Wählen Sie zuerst eine Basis und ein Tier.</translation>
    </message>
    <message>
        <source>%1 + %2</source>
        <translation>%1 + %2</translation>
    </message>
    <message>
        <source>Evaluating %1 + %2…</source>
        <translation>%1 + %2 wird ausgewertet …</translation>
    </message>
    <message>
        <source>Run design: choose a base and an animal first.</source>
        <translation>Entwurf starten: Wählen Sie zuerst eine Basis und ein Tier.</translation>
    </message>
    <message>
        <source>Designing %1 + %2…</source>
        <translation>Entwurf von %1 + %2 …</translation>
    </message>
    <message>
        <source>Plugin: %1</source>
        <translation>Plugin: %1</translation>
    </message>
    <message>
        <source>Design cancelled; nothing was changed.</source>
        <translation>Entwurf abgebrochen; nichts wurde geändert.</translation>
    </message>
    <message>
        <source>Design cancelled.</source>
        <translation>Entwurf abgebrochen.</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>Fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Design failed: %1</source>
        <translation>Entwurf fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>The design could not be made:
%1</source>
        <translation>Der Entwurf konnte nicht erstellt werden:
%1</translation>
    </message>
    <message>
        <source>Designed %1 + %2 in %3 s: E %4 → %5 after %6 generations; %7 faces.</source>
        <translation>%1 + %2 in %3 s entworfen: E %4 → %5 nach %6 Generationen; %7 Flächen.</translation>
    </message>
    <message>
        <source>Result: %1</source>
        <translation>Ergebnis: %1</translation>
    </message>
    <message>
        <source>No design yet: press Run design.</source>
        <translation>Noch kein Entwurf: Klicken Sie auf „Entwurf starten“.</translation>
    </message>
    <message>
        <source>Choose a base and an animal in the Library.</source>
        <translation>Wählen Sie in der Bibliothek eine Basis und ein Tier.</translation>
    </message>
    <message>
        <source>Result: %1 + %2, %3 faces; E(φ, w) %4 after the search, %5 after %6 generations (seed %7).</source>
        <translation>Ergebnis: %1 + %2, %3 Flächen; E(φ, w) %4 nach der Suche, %5 nach %6 Generationen (Startwert %7).</translation>
    </message>
    <message>
        <source>Printable (closed, manifold, one piece).</source>
        <translation>Druckbar (geschlossen, mannigfaltig, ein Stück).</translation>
    </message>
    <message>
        <source>Printability: %1.</source>
        <translation>Druckbarkeit: %1.</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Abgebrochen.</translation>
    </message>
    <message>
        <source>Energy evaluation cancelled.</source>
        <translation>Energieauswertung abgebrochen.</translation>
    </message>
    <message>
        <source>Energy evaluation failed: %1</source>
        <translation>Energieauswertung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>The energy could not be evaluated:
%1</source>
        <translation>Die Energie konnte nicht ausgewertet werden:
%1</translation>
    </message>
    <message>
        <source>Energy evaluated in %1 s: total %2</source>
        <translation>Energie in %1 s ausgewertet: gesamt %2</translation>
    </message>
    <message>
        <source>Some energy terms were disabled because their plugin failed: %1</source>
        <translation>Einige Energieterme wurden deaktiviert, weil ihr Plugin fehlschlug: %1</translation>
    </message>
    <message>
        <source>disabled</source>
        <translation>deaktiviert</translation>
    </message>
    <message>
        <source>Total E(φ, w)</source>
        <translation>Gesamt E(φ, w)</translation>
    </message>
    <message>
        <source>%1, animal at rest: E(φ, w) = %2 (evaluated in %3 s).</source>
        <translation>%1, Tier in Ruhelage: E(φ, w) = %2 (in %3 s ausgewertet).</translation>
    </message>
    <message>
        <source>%1 of %2 animal proxy vertices lie in restricted zones (magenta in the view).</source>
        <translation>%1 von %2 Eckpunkten des Tier-Stellvertreters liegen in Sperrzonen (in der Ansicht magenta).</translation>
    </message>
    <message>
        <source>Re-selection from the cached search (Sec. 8)</source>
        <translation>Neuauswahl aus der zwischengespeicherten Suche (Abschn. 8)</translation>
    </message>
    <message>
        <source>Refine from this</source>
        <translation>Von hier verfeinern</translation>
    </message>
    <message>
        <source>Refine the selected correspondence with the current weights and merge it (Ctrl+Shift+F)</source>
        <translation>Die ausgewählte Zuordnung mit den aktuellen Gewichten verfeinern und verschmelzen (Ctrl+Shift+F)</translation>
    </message>
    <message>
        <source>Base-shape control (Sec. 8)</source>
        <translation>Steuerung der Basisform (Abschn. 8)</translation>
    </message>
    <message>
        <source>Base stiffness (w_df^b)</source>
        <translation>Steifigkeit der Basis (w_df^b)</translation>
    </message>
    <message>
        <source>After a design: how strongly the base keeps its proportions. Moving it re-fits only the base&apos;s part scales, the animal following, and shows the result live</source>
        <translation>Nach einem Entwurf: wie stark die Basis ihre Proportionen behält. Beim Verschieben werden nur die Teilskalierungen der Basis neu angepasst, das Tier folgt, und das Ergebnis wird sofort angezeigt</translation>
    </message>
    <message>
        <source>Merge this shape</source>
        <translation>Diese Form verschmelzen</translation>
    </message>
    <message>
        <source>Merge the animal into the controlled base shape as a new result (Ctrl+Shift+M)</source>
        <translation>Das Tier mit der gesteuerten Basisform zu einem neuen Ergebnis verschmelzen (Ctrl+Shift+M)</translation>
    </message>
    <message>
        <source>Base segment removals (Sec. 7.3)</source>
        <translation>Entfernen von Basissegmenten (Abschn. 7.3)</translation>
    </message>
    <message>
        <source>Remove covered base segments automatically</source>
        <translation>Verdeckte Basissegmente automatisch entfernen</translation>
    </message>
    <message>
        <source>Remove a base segment when the animal segment on it covers it, no gash is revealed and its neighbours are overlapped; every decision is written to the Log</source>
        <translation>Ein Basissegment entfernen, wenn das zugeordnete Tiersegment es ersetzt, keine Schnittwunde sichtbar wird und seine Nachbarn überlappt werden; jede Entscheidung steht im Protokoll</translation>
    </message>
    <message>
        <source>Always remove these base segments:</source>
        <translation>Diese Basissegmente immer entfernen:</translation>
    </message>
    <message>
        <source>Checked segments of the base are cut away by the next merge</source>
        <translation>Markierte Segmente der Basis werden beim nächsten Verschmelzen entfernt</translation>
    </message>
    <message>
        <source>The cached search is not stored in project files: run the design again to re-select with new weights.</source>
        <translation>Die zwischengespeicherte Suche wird nicht in Projektdateien gespeichert: Entwurf erneut ausführen, um mit neuen Gewichten neu auszuwählen.</translation>
    </message>
    <message>
        <source>After a design, moving a weight shows here which correspondence the new weights select, without searching again.</source>
        <translation>Nach einem Entwurf zeigt das Verschieben eines Gewichts hier, welche Zuordnung die neuen Gewichte wählen, ohne erneut zu suchen.</translation>
    </message>
    <message>
        <source>No feasible node of the cached search under these weights.</source>
        <translation>Kein zulässiger Knoten der zwischengespeicherten Suche unter diesen Gewichten.</translation>
    </message>
    <message>
        <source>Node %1 of %2 — correspondence: %3, E = %4</source>
        <translation>Knoten %1 von %2 — Zuordnung: %3, E = %4</translation>
    </message>
    <message>
        <source>(the node the current result was refined from)</source>
        <translation>(der Knoten, von dem das aktuelle Ergebnis verfeinert wurde)</translation>
    </message>
    <message>
        <source>(differs from the current result&apos;s node %1)</source>
        <translation>(weicht vom Knoten %1 des aktuellen Ergebnisses ab)</translation>
    </message>
    <message>
        <source>Move the slider to re-fit the base&apos;s proportions live.</source>
        <translation>Schieberegler bewegen, um die Proportionen der Basis live neu anzupassen.</translation>
    </message>
    <message>
        <source>Available after a design (not after reopening a project).</source>
        <translation>Verfügbar nach einem Entwurf (nicht nach dem erneuten Öffnen eines Projekts).</translation>
    </message>
    <message>
        <source>Busy: another computation uses the plugins; try again when it has finished.</source>
        <translation>Beschäftigt: eine andere Berechnung verwendet die Plugins; bitte erneut versuchen, wenn sie beendet ist.</translation>
    </message>
    <message>
        <source>Base-shape control failed: %1</source>
        <translation>Steuerung der Basisform fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>w_df^b = %1: deformation energy %2 after %3 steps (%4 ms); base part scales %5 – %6.</source>
        <translation>w_df^b = %1: Deformationsenergie %2 nach %3 Schritten (%4 ms); Teilskalierungen der Basis %5 – %6.</translation>
    </message>
    <message>
        <source>segment %1</source>
        <translation>Segment %1</translation>
    </message>
    <message>
        <source>Refining %1 + %2 from search node %3 (%4)…</source>
        <translation>Verfeinere %1 + %2 ab Suchknoten %3 (%4)…</translation>
    </message>
    <message>
        <source>Merging %1 + %2 with the controlled base shape (w_df^b = %3)…</source>
        <translation>Verschmelze %1 + %2 mit der gesteuerten Basisform (w_df^b = %3)…</translation>
    </message>
    <message>
        <source>Merge: %1</source>
        <translation>Verschmelzen: %1</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Pause the running design after the current batch, or resume it from there (F8)</source>
        <translation>Den laufenden Entwurf nach dem aktuellen Stapel anhalten oder von dort fortsetzen (F8)</translation>
    </message>
    <message>
        <source>&amp;Pause Design</source>
        <translation>Entwurf &amp;anhalten</translation>
    </message>
    <message>
        <source>F8</source>
        <translation>F8</translation>
    </message>
    <message>
        <source>Pause the running search or refinement; press again to resume from the same state</source>
        <translation>Die laufende Suche oder Verfeinerung anhalten; erneut drücken, um im selben Zustand fortzufahren</translation>
    </message>
    <message>
        <source>Pose &amp;Handles</source>
        <translation>Posen-&amp;Griffe</translation>
    </message>
    <message>
        <source>Ctrl+Shift+H</source>
        <translation>Ctrl+Shift+H</translation>
    </message>
    <message>
        <source>Show the animal&apos;s handles over the result; drag one to pin it in the view plane</source>
        <translation>Die Griffe des Tiers über dem Ergebnis zeigen; einen ziehen, um ihn in der Ansichtsebene festzuhalten</translation>
    </message>
    <message>
        <source>Refine from This &amp;Pose</source>
        <translation>Aus dieser &amp;Pose verfeinern</translation>
    </message>
    <message>
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <source>Refine the result with the pinned handles held where you dropped them, and merge</source>
        <translation>Das Ergebnis verfeinern, wobei die festgehaltenen Griffe dort bleiben, wo Sie sie abgelegt haben, und verschmelzen</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Fortsetzen</translation>
    </message>
    <message>
        <source>&amp;Resume Design</source>
        <translation>Entwurf &amp;fortsetzen</translation>
    </message>
    <message>
        <source>Paused — Resume (F8) continues from here; Cancel stops.</source>
        <translation>Angehalten — Fortsetzen (F8) macht hier weiter; Abbrechen beendet.</translation>
    </message>
    <message>
        <source>Resuming…</source>
        <translation>Wird fortgesetzt…</translation>
    </message>
    <message>
        <source>Design paused.</source>
        <translation>Entwurf angehalten.</translation>
    </message>
    <message>
        <source>Design resumed.</source>
        <translation>Entwurf fortgesetzt.</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>Angehalten</translation>
    </message>
    <message>
        <source>The pinned handles belong to another base or animal: this run ignores them.</source>
        <translation>Die festgehaltenen Griffe gehören zu einer anderen Basis oder einem anderen Tier: dieser Lauf ignoriert sie.</translation>
    </message>
    <message>
        <source>Further animal %1 is no longer in the project: skipped.</source>
        <translation>Das weitere Tier %1 ist nicht mehr im Projekt: übersprungen.</translation>
    </message>
    <message numerus="yes">
        <source>Refining %1 + %2 from the pose (%n pinned handle(s))…</source>
        <translation>
            <numerusform>%1 + %2 wird aus der Pose verfeinert (%n festgehaltener Griff)…</numerusform>
            <numerusform>%1 + %2 wird aus der Pose verfeinert (%n festgehaltene Griffe)…</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>(and %n further animal(s))</source>
        <translation>
            <numerusform>(und %n weiteres Tier)</numerusform>
            <numerusform>(und %n weitere Tiere)</numerusform>
        </translation>
    </message>
    <message>
        <source>Animal %1: E %2 → %3 (%4)</source>
        <translation>Tier %1: E %2 → %3 (%4)</translation>
    </message>
    <message>
        <source>Use %1 in the design (on by default)</source>
        <translation>%1 im Entwurf verwenden (standardmäßig an)</translation>
    </message>
    <message>
        <source>Use %1 in the design (off by default)</source>
        <translation>%1 im Entwurf verwenden (standardmäßig aus)</translation>
    </message>
    <message>
        <source>Term parameters</source>
        <translation>Term-Parameter</translation>
    </message>
    <message>
        <source>The parameters each energy term declares; a changed value applies to the next evaluation or design</source>
        <translation>Die Parameter, die jeder Energieterm deklariert; ein geänderter Wert gilt ab der nächsten Auswertung oder dem nächsten Entwurf</translation>
    </message>
    <message>
        <source>Let placements without a correspondence compete</source>
        <translation>Platzierungen ohne Korrespondenz mitkonkurrieren lassen</translation>
    </message>
    <message>
        <source>Off: the search picks the best correspondence and uses the rest poses and rigid placements only when no correspondence is feasible (Sec. 7.1). On: they compete on energy alone, which often leaves the animal beside or inside the base</source>
        <translation>Aus: Die Suche wählt die beste Korrespondenz und nutzt Ruheposen und starre Platzierungen nur, wenn keine Korrespondenz zulässig ist (Abschn. 7.1). An: Sie konkurrieren allein über die Energie, was das Tier oft neben oder in der Basis lässt</translation>
    </message>
    <message>
        <source>Check at least one energy term.</source>
        <translation>Mindestens einen Energieterm auswählen.</translation>
    </message>
    <message>
        <source>Quality: %1</source>
        <translation>Qualität: %1</translation>
    </message>
    <message>
        <source>Quality: %1.</source>
        <translation>Qualität: %1.</translation>
    </message>
</context>
<context>
    <name>DesignSession</name>
    <message>
        <source>rigid placement (no segment pairs)</source>
        <translation>starre Platzierung (keine Segmentpaare)</translation>
    </message>
    <message>
        <source>no segment pairs, turn %1×90°</source>
        <translation>keine Segmentpaare, Drehung %1×90°</translation>
    </message>
</context>
<context>
    <name>EnergyPlot</name>
    <message>
        <source>No refinement yet</source>
        <translation>Noch keine Verfeinerung</translation>
    </message>
    <message>
        <source>generation (1 – %1), best E(φ, w)</source>
        <translation>Generation (1 – %1), bestes E(φ, w)</translation>
    </message>
</context>
<context>
    <name>GashOverlay</name>
    <message>
        <source>Gash curves need the design run behind the result: run the design again (a reopened project keeps only the merged object).</source>
        <translation>Schnittwunden-Kurven brauchen den Entwurfslauf hinter dem Ergebnis: den Entwurf erneut ausführen (ein wieder geöffnetes Projekt behält nur das verschmolzene Objekt).</translation>
    </message>
    <message>
        <source>Gash curves could not be computed: %1</source>
        <translation>Schnittwunden-Kurven konnten nicht berechnet werden: %1</translation>
    </message>
    <message numerus="yes">
        <source>Gash curves: %n segment(s), total length %1 (%2 s)</source>
        <translation>
            <numerusform>Schnittwunden-Kurven: %n Abschnitt, Gesamtlänge %1 (%2 s)</numerusform>
            <numerusform>Schnittwunden-Kurven: %n Abschnitte, Gesamtlänge %1 (%2 s)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>LabelsDock</name>
    <message>
        <source>Labels</source>
        <translation>Beschriftungen</translation>
    </message>
    <message>
        <source>Base</source>
        <translation>Basis</translation>
    </message>
    <message>
        <source>Animal</source>
        <translation>Tier</translation>
    </message>
    <message>
        <source>Edit:</source>
        <translation>Bearbeiten:</translation>
    </message>
    <message>
        <source>Which axis of the mesh points up (views, grounding and salience cameras use it)</source>
        <translation>Welche Achse des Netzes nach oben zeigt (Ansichten, Bodenkontakt und Salienz-Kameras verwenden sie)</translation>
    </message>
    <message>
        <source>Up axis:</source>
        <translation>Hochachse:</translation>
    </message>
    <message>
        <source>Paint faces</source>
        <translation>Flächen malen</translation>
    </message>
    <message>
        <source>Drag over the shape in the view to move the faces under the brush into the chosen segment (right button still orbits)</source>
        <translation>Ziehen Sie in der Ansicht über die Form, um die Flächen unter dem Pinsel in das gewählte Segment zu verschieben (die rechte Taste dreht weiterhin die Ansicht)</translation>
    </message>
    <message>
        <source>into segment </source>
        <translation>in Segment </translation>
    </message>
    <message>
        <source>Segment to paint into; a new number creates a new segment</source>
        <translation>Zielsegment zum Malen; eine neue Nummer legt ein neues Segment an</translation>
    </message>
    <message>
        <source>Brush radius, in percent of the shape&apos;s size</source>
        <translation>Pinselradius in Prozent der Formgröße</translation>
    </message>
    <message>
        <source>Click a face in the view to select its segment. Double-click a cell to edit it.</source>
        <translation>Klicken Sie in der Ansicht auf eine Fläche, um ihr Segment auszuwählen. Doppelklicken Sie auf eine Zelle, um sie zu bearbeiten.</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: (none)</source>
        <translation>%1: (keine)</translation>
    </message>
    <message>
        <source>Choose a base and an animal in the Library.</source>
        <translation>Wählen Sie in der Bibliothek eine Basis und ein Tier.</translation>
    </message>
    <message>
        <source>%1 — %2 faces, %3 segments, role %4</source>
        <translation>%1 — %2 Flächen, %3 Segmente, Rolle %4</translation>
    </message>
    <message>
        <source>animal</source>
        <translation>Tier</translation>
    </message>
    <message>
        <source>base</source>
        <translation>Basis</translation>
    </message>
    <message>
        <source>Segment</source>
        <translation>Segment</translation>
    </message>
    <message>
        <source>Salient</source>
        <translation>Salient</translation>
    </message>
    <message>
        <source>Not salient</source>
        <translation>Nicht salient</translation>
    </message>
    <message>
        <source>What the brush paints: faces into a segment, or visual salience (Section 6.3) — salient faces should stay visible in the design</source>
        <translation>Was der Pinsel malt: Flächen in ein Segment oder visuelle Salienz (Abschnitt 6.3) — saliente Flächen sollen im Entwurf sichtbar bleiben</translation>
    </message>
    <message>
        <source>size:</source>
        <translation>Größe:</translation>
    </message>
    <message>
        <source>Painted salience: %1 faces salient, %2 not salient</source>
        <translation>Gemalte Salienz: %1 Flächen salient, %2 nicht salient</translation>
    </message>
    <message>
        <source>Brush</source>
        <translation>Pinsel</translation>
    </message>
    <message>
        <source>Fill</source>
        <translation>Füllen</translation>
    </message>
    <message>
        <source>Brush: the faces within the brush size. Fill: one click paints the connected region of the clicked face&apos;s segment</source>
        <translation>Pinsel: die Flächen innerhalb der Pinselgröße. Füllen: ein Klick malt den zusammenhängenden Bereich des Segments der angeklickten Fläche</translation>
    </message>
    <message>
        <source>Suggestion</source>
        <translation>Vorschlag</translation>
    </message>
    <message>
        <source>Show the suggested annotation of the shape (automatic upright, segments, names, labels, salience) to accept or discard; again: back to the segments</source>
        <translation>Die vorgeschlagene Annotation der Form zeigen (automatische Aufrichtung, Segmente, Namen, Labels, Salienz), um sie zu übernehmen oder zu verwerfen; nochmals: zurück zu den Segmenten</translation>
    </message>
    <message>
        <source>Suggestion •</source>
        <translation>Vorschlag •</translation>
    </message>
</context>
<context>
    <name>LibraryDock</name>
    <message>
        <source>Library</source>
        <translation>Bibliothek</translation>
    </message>
    <message>
        <source>Search by name, category or tag…</source>
        <translation>Nach Name, Kategorie oder Schlagwort suchen …</translation>
    </message>
    <message>
        <source>All roles</source>
        <translation>Alle Rollen</translation>
    </message>
    <message>
        <source>Bases</source>
        <translation>Basen</translation>
    </message>
    <message>
        <source>Animals</source>
        <translation>Tiere</translation>
    </message>
    <message>
        <source>All categories</source>
        <translation>Alle Kategorien</translation>
    </message>
    <message>
        <source>Use in design</source>
        <translation>Im Entwurf verwenden</translation>
    </message>
    <message>
        <source>Make the selected shape the base or the animal (by its role). Double-click does the same.</source>
        <translation>Die ausgewählte Form (je nach Rolle) zur Basis oder zum Tier machen. Ein Doppelklick bewirkt dasselbe.</translation>
    </message>
    <message>
        <source>Import mesh…</source>
        <translation>Netz importieren …</translation>
    </message>
    <message>
        <source>Read a mesh file (OFF, OBJ, PLY, STL, glTF) with its sidecars into the library</source>
        <translation>Eine Netzdatei (OFF, OBJ, PLY, STL, glTF) mit ihren Begleitdateien in die Bibliothek einlesen</translation>
    </message>
    <message>
        <source>Generating the default library… %1 shapes so far</source>
        <translation>Standardbibliothek wird erzeugt … bisher %1 Formen</translation>
    </message>
    <message numerus="yes">
        <source>%n shape(s)</source>
        <translation>
            <numerusform>%n Form</numerusform>
            <numerusform>%n Formen</numerusform>
        </translation>
    </message>
    <message>
        <source>Sort by name</source>
        <translation>Nach Name sortieren</translation>
    </message>
    <message>
        <source>Most similar to the base</source>
        <translation>Der Basis am ähnlichsten</translation>
    </message>
    <message>
        <source>Most similar to the animal</source>
        <translation>Dem Tier am ähnlichsten</translation>
    </message>
    <message>
        <source>Order the shapes by name, or by the graph-kernel similarity of their part structure to the shape chosen as base or animal (Section 5.1: similar pairs make good designs)</source>
        <translation>Die Formen nach Name ordnen oder nach der Graph-Kernel-Ähnlichkeit ihrer Teilstruktur zur als Basis oder Tier gewählten Form (Abschnitt 5.1: ähnliche Paare ergeben gute Entwürfe)</translation>
    </message>
    <message>
        <source>Sorted by graph-kernel score against %1.</source>
        <translation>Nach Graph-Kernel-Wert gegenüber %1 sortiert.</translation>
    </message>
    <message>
        <source>Choose a base to sort by similarity to it.</source>
        <translation>Eine Basis wählen, um nach Ähnlichkeit zu ihr zu sortieren.</translation>
    </message>
    <message>
        <source>Choose an animal to sort by similarity to it.</source>
        <translation>Ein Tier wählen, um nach Ähnlichkeit zu ihm zu sortieren.</translation>
    </message>
    <message numerus="yes">
        <source>Computing shape graphs… (%n left)</source>
        <translation>
            <numerusform>Formgraphen werden berechnet… (%n übrig)</numerusform>
            <numerusform>Formgraphen werden berechnet… (%n übrig)</numerusform>
        </translation>
    </message>
    <message>
        <source>The chosen shape has no graph in the library: sorted by name.</source>
        <translation>Die gewählte Form hat keinen Graphen in der Bibliothek: nach Name sortiert.</translation>
    </message>
</context>
<context>
    <name>LibraryModel</name>
    <message>
        <source>animal</source>
        <translation>Tier</translation>
    </message>
    <message>
        <source>base</source>
        <translation>Basis</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;%2 · %3&lt;br&gt;%4 faces, %5 segments&lt;br&gt;%6%7</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;%2 · %3&lt;br&gt;%4 Flächen, %5 Segmente&lt;br&gt;%6%7</translation>
    </message>
    <message>
        <source>no category</source>
        <translation>keine Kategorie</translation>
    </message>
    <message>
        <source>&lt;br&gt;tags: %1</source>
        <translation>&lt;br&gt;Schlagwörter: %1</translation>
    </message>
    <message>
        <source>reference</source>
        <translation>Referenz</translation>
    </message>
    <message>
        <source>no score</source>
        <translation>kein Wert</translation>
    </message>
    <message>
        <source>score %1</source>
        <translation>Wert %1</translation>
    </message>
    <message>
        <source>&lt;br&gt;graph-kernel score against %1: %2</source>
        <translation>&lt;br&gt;Graph-Kernel-Wert gegenüber %1: %2</translation>
    </message>
    <message>
        <source>not available</source>
        <translation>nicht verfügbar</translation>
    </message>
</context>
<context>
    <name>LibraryRanking</name>
    <message>
        <source>No shape graph for %1 (it is left out of similarity sorting): %2</source>
        <translation>Kein Formgraph für %1 (bleibt beim Ähnlichkeitssortieren außen vor): %2</translation>
    </message>
</context>
<context>
    <name>LogDock</name>
    <message>
        <source>Log</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Leeren</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>Zoomorph projects (*.%1)</source>
        <translation>Zoomorph-Projekte (*.%1)</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>Automatisches Speichern fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>3D view unavailable: %1</source>
        <translation>3D-Ansicht nicht verfügbar: %1</translation>
    </message>
    <message numerus="yes">
        <source>Refinement of %1 + %2: best energy per generation (%n generation(s))</source>
        <translation>
            <numerusform>Verfeinerung von %1 + %2: beste Energie je Generation (%n Generation)</numerusform>
            <numerusform>Verfeinerung von %1 + %2: beste Energie je Generation (%n Generationen)</numerusform>
        </translation>
    </message>
    <message>
        <source>Designing…</source>
        <translation>Entwurf läuft …</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Abgebrochen.</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>Fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Zoomorph Studio %1 (Qt %2, VTK %3)</source>
        <translation>Zoomorph Studio %1 (Qt %2, VTK %3)</translation>
    </message>
    <message>
        <source>3D view: %1</source>
        <translation>3D-Ansicht: %1</translation>
    </message>
    <message numerus="yes">
        <source>Plugins: %n found</source>
        <translation>
            <numerusform>Plugins: %n gefunden</numerusform>
            <numerusform>Plugins: %n gefunden</numerusform>
        </translation>
    </message>
    <message>
        <source>Plugin: %1</source>
        <translation>Plugin: %1</translation>
    </message>
    <message>
        <source>Undo History</source>
        <translation>Rückgängig-Verlauf</translation>
    </message>
    <message>
        <source>&lt;opened&gt;</source>
        <translation>&lt;geöffnet&gt;</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;New Project</source>
        <translation>&amp;Neues Projekt</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>Ö&amp;ffnen …</translation>
    </message>
    <message>
        <source>Open a project or a mesh</source>
        <translation>Ein Projekt oder ein Netz öffnen</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Speichern &amp;unter …</translation>
    </message>
    <message>
        <source>&amp;Import Mesh…</source>
        <translation>Netz &amp;importieren …</translation>
    </message>
    <message>
        <source>Ctrl+I</source>
        <translation>Ctrl+I</translation>
    </message>
    <message>
        <source>&amp;Export Design Result…</source>
        <translation>Entwurfsergebnis &amp;exportieren …</translation>
    </message>
    <message>
        <source>Ctrl+Shift+X</source>
        <translation>Ctrl+Shift+X</translation>
    </message>
    <message>
        <source>Write the merged object to a mesh file (PLY, OBJ, STL or OFF) for printing</source>
        <translation>Das verschmolzene Objekt zum Drucken in eine Netzdatei (PLY, OBJ, STL oder OFF) schreiben</translation>
    </message>
    <message>
        <source>Save Scree&amp;nshot…</source>
        <translation>Bildschirm&amp;foto speichern …</translation>
    </message>
    <message>
        <source>Ctrl+Shift+P</source>
        <translation>Ctrl+Shift+P</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>Ctrl+Z</source>
        <translation>Ctrl+Z</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <source>Ctrl+Shift+Z</source>
        <translation>Ctrl+Shift+Z</translation>
    </message>
    <message>
        <source>Ctrl+Y</source>
        <translation>Ctrl+Y</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Front View</source>
        <translation>&amp;Vorderansicht</translation>
    </message>
    <message>
        <source>&amp;Side View</source>
        <translation>&amp;Seitenansicht</translation>
    </message>
    <message>
        <source>&amp;Top View</source>
        <translation>&amp;Draufsicht</translation>
    </message>
    <message>
        <source>&amp;Three-Quarter View</source>
        <translation>D&amp;reiviertelansicht</translation>
    </message>
    <message>
        <source>&amp;Reset Camera</source>
        <translation>Kamera &amp;zurücksetzen</translation>
    </message>
    <message>
        <source>Alt+0</source>
        <translation>Alt+0</translation>
    </message>
    <message>
        <source>Colour by &amp;Segment</source>
        <translation>Nach &amp;Segment färben</translation>
    </message>
    <message>
        <source>Colour by &amp;VDR Label</source>
        <translation>Nach &amp;VDR-Beschriftung färben</translation>
    </message>
    <message>
        <source>Colour by Sa&amp;lience</source>
        <translation>Nach Sa&amp;lienz färben</translation>
    </message>
    <message>
        <source>&amp;Plain Colour</source>
        <translation>&amp;Einfarbig</translation>
    </message>
    <message>
        <source>Show S&amp;keleton</source>
        <translation>S&amp;kelett anzeigen</translation>
    </message>
    <message>
        <source>Ctrl+K</source>
        <translation>Ctrl+K</translation>
    </message>
    <message>
        <source>Show &amp;Evaluated Placement</source>
        <translation>Ausgewertete &amp;Platzierung anzeigen</translation>
    </message>
    <message>
        <source>Ctrl+Shift+E</source>
        <translation>Ctrl+Shift+E</translation>
    </message>
    <message>
        <source>After &quot;Evaluate energy&quot;: the animal where the design places it on the base, with the parts that intrude into restricted zones in magenta</source>
        <translation>Nach „Energie auswerten“: das Tier dort, wo der Entwurf es auf der Basis platziert; Teile, die in Sperrzonen eindringen, in Magenta</translation>
    </message>
    <message>
        <source>&amp;Docks</source>
        <translation>&amp;Docks</translation>
    </message>
    <message>
        <source>Reset &amp;Layout</source>
        <translation>&amp;Layout zurücksetzen</translation>
    </message>
    <message>
        <source>&amp;Design</source>
        <translation>&amp;Entwurf</translation>
    </message>
    <message>
        <source>&amp;Evaluate Energy</source>
        <translation>Energie &amp;auswerten</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>&amp;Abbrechen</translation>
    </message>
    <message>
        <source>Ctrl+.</source>
        <translation>Ctrl+.</translation>
    </message>
    <message>
        <source>&amp;Run Design</source>
        <translation>Entwurf &amp;starten</translation>
    </message>
    <message>
        <source>Ctrl+R</source>
        <translation>Ctrl+R</translation>
    </message>
    <message>
        <source>Search a placement, refine it with CMA-ES and merge the animal into the base</source>
        <translation>Eine Platzierung suchen, sie mit CMA-ES verfeinern und das Tier mit der Basis verschmelzen</translation>
    </message>
    <message>
        <source>Show Design &amp;Result</source>
        <translation>Entwurfs&amp;ergebnis anzeigen</translation>
    </message>
    <message>
        <source>Ctrl+Shift+R</source>
        <translation>Ctrl+Shift+R</translation>
    </message>
    <message>
        <source>Show the merged object instead of the base and the animal</source>
        <translation>Das verschmolzene Objekt statt Basis und Tier anzeigen</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;Plugins…</source>
        <translation>&amp;Plugins …</translation>
    </message>
    <message>
        <source>&amp;About Zoomorph Studio</source>
        <translation>Ü&amp;ber Zoomorph Studio</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Haupt</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <source>%1[*] — Zoomorph Studio</source>
        <translation>%1[*] — Zoomorph Studio</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>Base: %1 · Animal: %2</source>
        <translation>Basis: %1 · Tier: %2</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(keine)</translation>
    </message>
    <message>
        <source>Clear Menu</source>
        <translation>Menü leeren</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <source>The project &quot;%1&quot; has unsaved changes. Save them?</source>
        <translation>Das Projekt „%1“ hat ungespeicherte Änderungen. Speichern?</translation>
    </message>
    <message>
        <source>New project.</source>
        <translation>Neues Projekt.</translation>
    </message>
    <message>
        <source>Opened project %1.</source>
        <translation>Projekt %1 geöffnet.</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <source>Open project</source>
        <translation>Projekt öffnen</translation>
    </message>
    <message>
        <source>The project could not be opened; nothing was changed.
%1</source>
        <translation>Das Projekt konnte nicht geöffnet werden; nichts wurde geändert.
%1</translation>
    </message>
    <message>
        <source>Save project</source>
        <translation>Projekt speichern</translation>
    </message>
    <message>
        <source>The project could not be saved.
%1</source>
        <translation>Das Projekt konnte nicht gespeichert werden.
%1</translation>
    </message>
    <message>
        <source>Saved project %1.</source>
        <translation>Projekt %1 gespeichert.</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Export design result</source>
        <translation>Entwurfsergebnis exportieren</translation>
    </message>
    <message>
        <source>There is no design result yet: run the design first (Ctrl+R).</source>
        <translation>Es gibt noch kein Entwurfsergebnis: Starten Sie zuerst den Entwurf (Strg+R).</translation>
    </message>
    <message>
        <source>Export the design result</source>
        <translation>Das Entwurfsergebnis exportieren</translation>
    </message>
    <message>
        <source>%1-%2.ply</source>
        <translation>%1-%2.ply</translation>
    </message>
    <message>
        <source>Meshes (*.ply *.obj *.stl *.off)</source>
        <translation>Netze (*.ply *.obj *.stl *.off)</translation>
    </message>
    <message>
        <source>%1: cannot write this format (use .ply, .obj, .stl or .off)</source>
        <translation>%1: Dieses Format kann nicht geschrieben werden (verwenden Sie .ply, .obj, .stl oder .off)</translation>
    </message>
    <message>
        <source>The result could not be written.
%1</source>
        <translation>Das Ergebnis konnte nicht geschrieben werden.
%1</translation>
    </message>
    <message>
        <source>Exported the design result (%1 faces) to %2.</source>
        <translation>Entwurfsergebnis (%1 Flächen) nach %2 exportiert.</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 exportiert</translation>
    </message>
    <message>
        <source>Import a mesh</source>
        <translation>Ein Netz importieren</translation>
    </message>
    <message>
        <source>Importing %1…</source>
        <translation>%1 wird importiert …</translation>
    </message>
    <message>
        <source>Import mesh</source>
        <translation>Netz importieren</translation>
    </message>
    <message>
        <source>The mesh could not be imported; nothing was changed.
%1</source>
        <translation>Das Netz konnte nicht importiert werden; nichts wurde geändert.
%1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Imported %1 (%2 faces) as the %3.</source>
        <translation>%1 (%2 Flächen) als %3 importiert.</translation>
    </message>
    <message>
        <source>animal</source>
        <translation>Tier</translation>
    </message>
    <message>
        <source>base</source>
        <translation>Basis</translation>
    </message>
    <message>
        <source>Using %1 as the %2.</source>
        <translation>%1 wird als %2 verwendet.</translation>
    </message>
    <message>
        <source>Open shape</source>
        <translation>Form öffnen</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is neither a default-library shape (%2) nor a file.</source>
        <translation>„%1“ ist weder eine Form der Standardbibliothek (%2) noch eine Datei.</translation>
    </message>
    <message>
        <source>An autosaved project could not be read and was removed: %1</source>
        <translation>Ein automatisch gespeichertes Projekt konnte nicht gelesen werden und wurde entfernt: %1</translation>
    </message>
    <message>
        <source>an untitled project</source>
        <translation>ein unbenanntes Projekt</translation>
    </message>
    <message>
        <source>Recover unsaved work</source>
        <translation>Ungespeicherte Arbeit wiederherstellen</translation>
    </message>
    <message>
        <source>Zoomorph Studio did not exit normally. Recover the autosaved state of %1 from %2?</source>
        <translation>Zoomorph Studio wurde nicht normal beendet. Den automatisch gespeicherten Stand von %1 vom %2 wiederherstellen?</translation>
    </message>
    <message>
        <source>Autosaved work discarded.</source>
        <translation>Automatisch gespeicherte Arbeit verworfen.</translation>
    </message>
    <message>
        <source>Recovered autosaved work (%1).</source>
        <translation>Automatisch gespeicherte Arbeit wiederhergestellt (%1).</translation>
    </message>
    <message>
        <source>Save screenshot</source>
        <translation>Bildschirmfoto speichern</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
    <message>
        <source>%1: could not be written</source>
        <translation>%1: konnte nicht geschrieben werden</translation>
    </message>
    <message>
        <source>Screenshot saved to %1.</source>
        <translation>Bildschirmfoto in %1 gespeichert.</translation>
    </message>
    <message>
        <source>About Zoomorph Studio</source>
        <translation>Über Zoomorph Studio</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Zoomorph Studio %1&lt;/h3&gt;&lt;p&gt;Computational zoomorphic design: merging a man-made base shape with an animal into one object that keeps the base&apos;s function, after Duncan et al., &quot;Zoomorphic Design&quot; (SIGGRAPH 2015).&lt;/p&gt;&lt;p&gt;Qt %2 · VTK %3&lt;br&gt;3D view: %4&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Zoomorph Studio %1&lt;/h3&gt;&lt;p&gt;Computergestütztes zoomorphes Design: eine von Menschen gemachte Basisform und ein Tier zu einem Objekt verschmelzen, das die Funktion der Basis behält, nach Duncan et al., „Zoomorphic Design“ (SIGGRAPH 2015).&lt;/p&gt;&lt;p&gt;Qt %2 · VTK %3&lt;br&gt;3D-Ansicht: %4&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Plugins</source>
        <translation>Plugins</translation>
    </message>
    <message>
        <source>No plugins were found.</source>
        <translation>Es wurden keine Plugins gefunden.</translation>
    </message>
    <message>
        <source>Re&amp;fine from Selected Node</source>
        <translation>Vom ausgewählten Knoten ver&amp;feinern</translation>
    </message>
    <message>
        <source>Ctrl+Shift+F</source>
        <translation>Ctrl+Shift+F</translation>
    </message>
    <message>
        <source>Refine the correspondence the current weights select in the cached search, and merge it</source>
        <translation>Die Zuordnung, die die aktuellen Gewichte in der zwischengespeicherten Suche wählen, verfeinern und verschmelzen</translation>
    </message>
    <message>
        <source>&amp;Merge Controlled Base Shape</source>
        <translation>Gesteuerte Basisform &amp;verschmelzen</translation>
    </message>
    <message>
        <source>Ctrl+Shift+M</source>
        <translation>Ctrl+Shift+M</translation>
    </message>
    <message>
        <source>Merge the animal into the base shape set with the base-stiffness slider</source>
        <translation>Das Tier mit der über den Steifigkeitsregler eingestellten Basisform verschmelzen</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>&amp;Einstellungen…</translation>
    </message>
    <message>
        <source>Ctrl+,</source>
        <translation>Ctrl+,</translation>
    </message>
    <message>
        <source>Show &amp;Gash Curves</source>
        <translation>&amp;Schnittwunden-Kurven anzeigen</translation>
    </message>
    <message>
        <source>Ctrl+Shift+G</source>
        <translation>Ctrl+Shift+G</translation>
    </message>
    <message>
        <source>Over the design result: the curves where the base surface cuts the animal, in red</source>
        <translation>Über dem Entwurfsergebnis: die Kurven, an denen die Basisoberfläche das Tier schneidet, in Rot</translation>
    </message>
    <message>
        <source>Open a batch folder (zoomorph batch -o FOLDER)</source>
        <translation>Einen Stapel-Ordner öffnen (zoomorph batch -o ORDNER)</translation>
    </message>
    <message>
        <source>Open batch</source>
        <translation>Stapel öffnen</translation>
    </message>
    <message>
        <source>Opened the batch %1 (%2 pairs).</source>
        <translation>Stapel %1 geöffnet (%2 Paare).</translation>
    </message>
    <message>
        <source>Open batch pair</source>
        <translation>Stapelpaar öffnen</translation>
    </message>
    <message>
        <source>Opened %1 + %2 with its batch result %3.</source>
        <translation>%1 + %2 mit dem Stapelergebnis %3 geöffnet.</translation>
    </message>
    <message>
        <source>Automatic annotation</source>
        <translation>Automatische Annotation</translation>
    </message>
    <message>
        <source>%1
The shape stays as it was: segment and label it by hand, or choose other settings and press Suggest.</source>
        <translation>%1
Die Form bleibt, wie sie war: Segmentieren und beschriften Sie sie von Hand, oder wählen Sie andere Einstellungen und drücken Sie „Vorschlagen“.</translation>
    </message>
    <message>
        <source>Suggested an annotation of %1: accept or discard it in the Labels dock.</source>
        <translation>Annotation von %1 vorgeschlagen: im Labels-Dock übernehmen oder verwerfen.</translation>
    </message>
    <message>
        <source>Open &amp;Batch…</source>
        <translation>&amp;Stapel öffnen…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+B</source>
        <translation>Ctrl+Shift+B</translation>
    </message>
    <message>
        <source>Annotating %1 automatically (upright, segments, names, labels, salience)…</source>
        <translation>%1 wird automatisch annotiert (Aufrichtung, Segmente, Namen, Labels, Salienz)…</translation>
    </message>
</context>
<context>
    <name>MonitorDock</name>
    <message>
        <source>Optimisation Monitor</source>
        <translation>Optimierungsmonitor</translation>
    </message>
    <message>
        <source>Run a design to see the energy per refinement generation.</source>
        <translation>Starten Sie einen Entwurf, um die Energie je Verfeinerungsgeneration zu sehen.</translation>
    </message>
</context>
<context>
    <name>PaintFacesCommand</name>
    <message>
        <source>Paint 1 face of %1 into segment %2</source>
        <translation>1 Fläche von %1 in Segment %2 malen</translation>
    </message>
    <message>
        <source>Paint %1 faces of %2 into segment %3</source>
        <translation>%1 Flächen von %2 in Segment %3 malen</translation>
    </message>
</context>
<context>
    <name>PaintSalienceCommand</name>
    <message>
        <source>Paint 1 face of %1 salient</source>
        <translation>1 Fläche von %1 als salient malen</translation>
    </message>
    <message>
        <source>Paint %1 faces of %2 salient</source>
        <translation>%1 Flächen von %2 als salient malen</translation>
    </message>
    <message>
        <source>Paint 1 face of %1 not salient</source>
        <translation>1 Fläche von %1 als nicht salient malen</translation>
    </message>
    <message>
        <source>Paint %1 faces of %2 not salient</source>
        <translation>%1 Flächen von %2 als nicht salient malen</translation>
    </message>
</context>
<context>
    <name>PosePanel</name>
    <message>
        <source>Pose: pinned handles (Sec. 9)</source>
        <translation>Pose: festgehaltene Griffe (Abschn. 9)</translation>
    </message>
    <message>
        <source>Handles held where you dropped them (base frame coordinates)</source>
        <translation>Griffe, die dort bleiben, wo Sie sie abgelegt haben (Koordinaten im Basisrahmen)</translation>
    </message>
    <message>
        <source>Unpin</source>
        <translation>Lösen</translation>
    </message>
    <message>
        <source>Release the selected handle: the refinement may move it again</source>
        <translation>Den ausgewählten Griff freigeben: die Verfeinerung darf ihn wieder bewegen</translation>
    </message>
    <message>
        <source>Clear all</source>
        <translation>Alle lösen</translation>
    </message>
    <message>
        <source>Release every pinned handle</source>
        <translation>Alle festgehaltenen Griffe freigeben</translation>
    </message>
    <message>
        <source>Unpin handle %1</source>
        <translation>Griff %1 lösen</translation>
    </message>
    <message>
        <source>Clear the pinned handles</source>
        <translation>Festgehaltene Griffe lösen</translation>
    </message>
    <message>
        <source>Handle %1 at (%2, %3, %4)</source>
        <translation>Griff %1 bei (%2, %3, %4)</translation>
    </message>
    <message>
        <source>After a design: turn on Pose handles (Ctrl+Shift+H) and drag a handle in the view to pin it.</source>
        <translation>Nach einem Entwurf: Posen-Griffe einschalten (Ctrl+Shift+H) und einen Griff in der Ansicht ziehen, um ihn festzuhalten.</translation>
    </message>
    <message>
        <source>Drag a handle in the view to pin it there (Ctrl+Shift+H shows the handles).</source>
        <translation>Einen Griff in der Ansicht ziehen, um ihn dort festzuhalten (Ctrl+Shift+H zeigt die Griffe).</translation>
    </message>
    <message numerus="yes">
        <source>%n handle(s) pinned: Refine from this pose holds them there.</source>
        <translation>
            <numerusform>%n Griff festgehalten: „Aus dieser Pose verfeinern“ hält ihn dort.</numerusform>
            <numerusform>%n Griffe festgehalten: „Aus dieser Pose verfeinern“ hält sie dort.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>Language of menus, docks and messages</source>
        <translation>Sprache der Menüs, Andockfenster und Meldungen</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Sprache:</translation>
    </message>
    <message>
        <source>The new language applies when Zoomorph Studio is started again.</source>
        <translation>Die neue Sprache gilt nach dem nächsten Start von Zoomorph Studio.</translation>
    </message>
</context>
<context>
    <name>ProjectDocument</name>
    <message>
        <source>segment %1</source>
        <translation>Segment %1</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <source>Choose %1 as the base</source>
        <translation>%1 als Basis wählen</translation>
    </message>
    <message>
        <source>Choose %1 as the animal</source>
        <translation>%1 als Tier wählen</translation>
    </message>
    <message>
        <source>Rename %1 of %2 to &quot;%3&quot;</source>
        <translation>%1 von %2 in „%3“ umbenennen</translation>
    </message>
    <message>
        <source>restricted</source>
        <translation>gesperrt</translation>
    </message>
    <message>
        <source>free</source>
        <translation>frei</translation>
    </message>
    <message>
        <source>Set %1 of %2 to %3, distance %4</source>
        <translation>%1 von %2 auf %3 setzen, Abstand %4</translation>
    </message>
    <message>
        <source>Mark %1 of %2 salient</source>
        <translation>%1 von %2 als salient markieren</translation>
    </message>
    <message>
        <source>Mark %1 of %2 not salient</source>
        <translation>%1 von %2 als nicht salient markieren</translation>
    </message>
    <message>
        <source>Accept the suggested annotation of %1</source>
        <translation>Vorgeschlagene Annotation von %1 übernehmen</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Zoomorph Studio</source>
        <translation>Zoomorph Studio</translation>
    </message>
</context>
<context>
    <name>RemoveShapeCommand</name>
    <message>
        <source>Close %1</source>
        <translation>%1 schließen</translation>
    </message>
</context>
<context>
    <name>SceneController</name>
    <message>
        <source>Paint faces of %1 into segment %2</source>
        <translation>Flächen von %1 in Segment %2 malen</translation>
    </message>
    <message>
        <source>Pin handle %1 of %2</source>
        <translation>Griff %1 von %2 festhalten</translation>
    </message>
    <message>
        <source>Paint salience onto %1</source>
        <translation>Salienz auf %1 malen</translation>
    </message>
    <message>
        <source>Erase salience from %1</source>
        <translation>Salienz von %1 entfernen</translation>
    </message>
</context>
<context>
    <name>SegmentDelegate</name>
    <message>
        <source>free</source>
        <translation>frei</translation>
    </message>
    <message>
        <source>restricted</source>
        <translation>gesperrt</translation>
    </message>
    <message>
        <source>number or inf</source>
        <translation>Zahl oder inf</translation>
    </message>
</context>
<context>
    <name>SegmentTableModel</name>
    <message>
        <source>restricted</source>
        <translation>gesperrt</translation>
    </message>
    <message>
        <source>free</source>
        <translation>frei</translation>
    </message>
    <message>
        <source>Zone α (Section 6.1): restricted zones keep the animal out near this part, free zones let it in.</source>
        <translation>Zone α (Abschnitt 6.1): Sperrzonen halten das Tier in der Nähe dieses Teils fern, freie Zonen lassen es hinein.</translation>
    </message>
    <message>
        <source>Distance β of the zone, in model units; type &quot;inf&quot; for ∞.</source>
        <translation>Abstand β der Zone in Modelleinheiten; „inf“ für ∞ eingeben.</translation>
    </message>
    <message>
        <source>Visually salient (Section 6.3): should stay visible in the design.</source>
        <translation>Visuell salient (Abschnitt 6.3): soll im Entwurf sichtbar bleiben.</translation>
    </message>
    <message>
        <source>Segment</source>
        <translation>Segment</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Zone α</source>
        <translation>Zone α</translation>
    </message>
    <message>
        <source>Distance β</source>
        <translation>Abstand β</translation>
    </message>
    <message>
        <source>Salient</source>
        <translation>Salient</translation>
    </message>
    <message>
        <source>Faces</source>
        <translation>Flächen</translation>
    </message>
</context>
<context>
    <name>SelectShapeCommand</name>
    <message>
        <source>Clear the base</source>
        <translation>Basis entfernen</translation>
    </message>
    <message>
        <source>Clear the animal</source>
        <translation>Tier entfernen</translation>
    </message>
    <message>
        <source>Use %1 as the base</source>
        <translation>%1 als Basis verwenden</translation>
    </message>
    <message>
        <source>Use %1 as the animal</source>
        <translation>%1 als Tier verwenden</translation>
    </message>
</context>
<context>
    <name>SetResultCommand</name>
    <message>
        <source>Design %1 + %2</source>
        <translation>Entwurf %1 + %2</translation>
    </message>
    <message>
        <source>Remove the design result</source>
        <translation>Das Entwurfsergebnis entfernen</translation>
    </message>
    <message>
        <source>Refine %1 + %2 from a search node</source>
        <translation>%1 + %2 ab einem Suchknoten verfeinern</translation>
    </message>
    <message>
        <source>Merge the controlled base shape of %1 + %2</source>
        <translation>Gesteuerte Basisform von %1 + %2 verschmelzen</translation>
    </message>
    <message>
        <source>Refine %1 + %2 from the pose</source>
        <translation>%1 + %2 aus der Pose verfeinern</translation>
    </message>
</context>
<context>
    <name>SetUpAxisCommand</name>
    <message>
        <source>Set up axis of %1 to %2</source>
        <translation>Hochachse von %1 auf %2 setzen</translation>
    </message>
</context>
<context>
    <name>SetWeightCommand</name>
    <message>
        <source>Set weight of %1 to %2</source>
        <translation>Gewicht von %1 auf %2 setzen</translation>
    </message>
</context>
<context>
    <name>ShapeCatalog</name>
    <message>
        <source>Default library shape %1 could not be generated: %2</source>
        <translation>Die Form %1 der Standardbibliothek konnte nicht erzeugt werden: %2</translation>
    </message>
</context>
<context>
    <name>ShapeScene::Impl</name>
    <message>
        <source>Colours: segments</source>
        <translation>Farben: Segmente</translation>
    </message>
    <message>
        <source>Colours: VDR labels (red = restricted, green = free; lighter = finite distance)</source>
        <translation>Farben: VDR-Beschriftungen (rot = gesperrt, grün = frei; heller = endlicher Abstand)</translation>
    </message>
    <message>
        <source>Colours: salience (orange = salient)</source>
        <translation>Farben: Salienz (orange = salient)</translation>
    </message>
    <message>
        <source>Colours: plain</source>
        <translation>Farben: einfarbig</translation>
    </message>
    <message>
        <source>Design result: the merged object (Ctrl+Shift+R shows the base and the animal)</source>
        <translation>Entwurfsergebnis: das verschmolzene Objekt (Strg+Umschalt+R zeigt Basis und Tier)</translation>
    </message>
    <message>
        <source>Evaluated placement: the animal on the base; magenta = inside a restricted zone</source>
        <translation>Ausgewertete Platzierung: das Tier auf der Basis; magenta = in einer Sperrzone</translation>
    </message>
    <message>
        <source>Red: gash curves, where the base surface cuts the animal</source>
        <translation>Rot: Schnittwunden-Kurven, an denen die Basisoberfläche das Tier schneidet</translation>
    </message>
</context>
<context>
    <name>SuggestionPanel</name>
    <message>
        <source>as base</source>
        <translation>als Basis</translation>
    </message>
    <message>
        <source>as animal</source>
        <translation>als Tier</translation>
    </message>
    <message>
        <source>Annotate the shape as a base (VDR labels from labelled bases) or as an animal (skeleton, skinning weights, salient head)</source>
        <translation>Die Form als Basis annotieren (VDR-Labels aus beschrifteten Basen) oder als Tier (Skelett, Skinning-Gewichte, salienter Kopf)</translation>
    </message>
    <message>
        <source>Category (chair, table, ...): the VDR labels come from the labelled bases of this category; empty: from every labelled base</source>
        <translation>Kategorie (chair, table, …): Die VDR-Labels stammen von den beschrifteten Basen dieser Kategorie; leer: von allen beschrifteten Basen</translation>
    </message>
    <message>
        <source>Suggest</source>
        <translation>Vorschlagen</translation>
    </message>
    <message>
        <source>Run the automatic annotation (upright, segmentation, names, labels, salience, skeleton)</source>
        <translation>Die automatische Annotation ausführen (Aufrichtung, Segmentierung, Namen, Labels, Salienz, Skelett)</translation>
    </message>
    <message>
        <source>Keep the segmentation</source>
        <translation>Segmentierung behalten</translation>
    </message>
    <message>
        <source>Name and label the current segments instead of segmenting the shape anew</source>
        <translation>Die vorhandenen Segmente benennen und beschriften, statt die Form neu zu segmentieren</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>Nr.</translation>
    </message>
    <message>
        <source>Suggested name</source>
        <translation>Vorgeschlagener Name</translation>
    </message>
    <message>
        <source>VDR label</source>
        <translation>VDR-Label</translation>
    </message>
    <message>
        <source>Salient</source>
        <translation>Salient</translation>
    </message>
    <message>
        <source>Saliency</source>
        <translation>Salienz</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>Fläche</translation>
    </message>
    <message>
        <source>Mean mesh saliency of the segment (Lee et al. 2005), 0 to 1: how much its curvature stands out from its surroundings</source>
        <translation>Mittlere Mesh-Salienz des Segments (Lee et al. 2005), 0 bis 1: wie stark seine Krümmung aus der Umgebung heraussticht</translation>
    </message>
    <message>
        <source>Accept</source>
        <translation>Übernehmen</translation>
    </message>
    <message>
        <source>Replace the shape&apos;s segments and labels with the suggestion (one undo step); edit them in the segment table afterwards</source>
        <translation>Segmente und Labels der Form durch den Vorschlag ersetzen (ein Rückgängig-Schritt); danach in der Segmenttabelle bearbeiten</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>Verwerfen</translation>
    </message>
    <message>
        <source>Starting the automatic annotation…</source>
        <translation>Automatische Annotation wird gestartet…</translation>
    </message>
    <message>
        <source>Annotating %1…</source>
        <translation>%1 wird annotiert…</translation>
    </message>
    <message>
        <source>No suggestion for %1: &quot;Suggest&quot; runs the automatic annotation.</source>
        <translation>Kein Vorschlag für %1: „Vorschlagen“ führt die automatische Annotation aus.</translation>
    </message>
    <message>
        <source>Up %1 (estimated, confidence %2)</source>
        <translation>Oben %1 (geschätzt, Konfidenz %2)</translation>
    </message>
    <message>
        <source>Up %1 (given)</source>
        <translation>Oben %1 (vorgegeben)</translation>
    </message>
    <message>
        <source>%1 segments as the %2, named from the %3</source>
        <translation>%1 Segmente als %2, benannt nach %3</translation>
    </message>
    <message>
        <source>animal</source>
        <translation>Tier</translation>
    </message>
    <message>
        <source>base</source>
        <translation>Basis</translation>
    </message>
    <message>
        <source>skeleton</source>
        <translation>dem Skelett</translation>
    </message>
    <message>
        <source>position</source>
        <translation>der Lage</translation>
    </message>
    <message>
        <source>VDR labels from %1 labelled base(s), %2 face overrides</source>
        <translation>VDR-Labels von %1 beschrifteten Basen, %2 Flächen-Überschreibungen</translation>
    </message>
    <message>
        <source>Salient: %1 (highest mesh saliency; no head found)</source>
        <translation>Salient: %1 (höchste Mesh-Salienz; kein Kopf gefunden)</translation>
    </message>
    <message>
        <source>Salient: %1</source>
        <translation>Salient: %1</translation>
    </message>
    <message>
        <source>Skeleton of %1 joints with bone-heat weights</source>
        <translation>Skelett mit %1 Gelenken und Bone-Heat-Gewichten</translation>
    </message>
    <message>
        <source>Deformer: free-form lattice (no skeleton)</source>
        <translation>Deformierer: Freiform-Gitter (kein Skelett)</translation>
    </message>
    <message>
        <source>restricted</source>
        <translation>gesperrt</translation>
    </message>
    <message>
        <source>free</source>
        <translation>frei</translation>
    </message>
    <message>
        <source>salient</source>
        <translation>salient</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
</context>
<context>
    <name>TermParameterPanel</name>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
</context>
<context>
    <name>VdrLabel</name>
    <message>
        <source>expected &quot;free&quot; or &quot;restricted&quot;</source>
        <translation>„free“ oder „restricted“ erwartet</translation>
    </message>
</context>
<context>
    <name>Viewport</name>
    <message>
        <source>&lt;h3&gt;3D view unavailable&lt;/h3&gt;&lt;p&gt;%1&lt;/p&gt;&lt;p&gt;Everything else works: the library, labels, design and project files do not need OpenGL.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;3D-Ansicht nicht verfügbar&lt;/h3&gt;&lt;p&gt;%1&lt;/p&gt;&lt;p&gt;Alles andere funktioniert: Bibliothek, Beschriftungen, Entwurf und Projektdateien brauchen kein OpenGL.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>none (%1)</source>
        <translation>keine (%1)</translation>
    </message>
    <message>
        <source>OpenGL %1 — %2</source>
        <translation>OpenGL %1 — %2</translation>
    </message>
</context>
<context>
    <name>VtkOpenGLWidget</name>
    <message>
        <source>The viewport got no valid OpenGL context.</source>
        <translation>Die Ansicht hat keinen gültigen OpenGL-Kontext erhalten.</translation>
    </message>
    <message>
        <source>The viewport got OpenGL %1.%2; VTK needs 3.2 or newer.</source>
        <translation>Die Ansicht hat OpenGL %1.%2 erhalten; VTK braucht 3.2 oder neuer.</translation>
    </message>
    <message>
        <source>VTK could not initialise from the OpenGL context (OpenGL %1.%2).</source>
        <translation>VTK konnte sich nicht mit dem OpenGL-Kontext initialisieren (OpenGL %1.%2).</translation>
    </message>
</context>
<context>
    <name>zm::doc</name>
    <message>
        <source>Preparing the design problem (placement, proxies, deformation model)…</source>
        <translation>Entwurfsproblem wird vorbereitet (Platzierung, Stellvertreter, Verformungsmodell) …</translation>
    </message>
    <message>
        <source>Searching correspondences and placements…</source>
        <translation>Zuordnungen und Platzierungen werden gesucht …</translation>
    </message>
    <message>
        <source>Refining: generation %1 of at most %2, E = %3</source>
        <translation type="vanished">Verfeinerung: Generation %1 von höchstens %2, E = %3</translation>
    </message>
    <message>
        <source>Searching: %1 of %2 candidates</source>
        <translation type="vanished">Suche: %1 von %2 Kandidaten</translation>
    </message>
    <message>
        <source>Deforming the full-resolution shapes…</source>
        <translation>Die Formen in voller Auflösung werden verformt …</translation>
    </message>
    <message>
        <source>Merging (removals, volumetric union, seam smoothing)…</source>
        <translation>Verschmelzen (Entfernungen, volumetrische Vereinigung, Nahtglättung) …</translation>
    </message>
    <message>
        <source>Merging: %1</source>
        <translation>Verschmelzen: %1</translation>
    </message>
    <message>
        <source>unknown error</source>
        <translation>unbekannter Fehler</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Fertig</translation>
    </message>
    <message>
        <source>Animal deformation</source>
        <translation type="vanished">Tierverformung</translation>
    </message>
    <message>
        <source>How far the animal is bent away from its rest shape (E_df^a, Eq. 3)</source>
        <translation type="vanished">Wie stark das Tier von seiner Ruheform abweicht (E_df^a, Gl. 3)</translation>
    </message>
    <message>
        <source>Base deformation</source>
        <translation type="vanished">Basisverformung</translation>
    </message>
    <message>
        <source>How much the base is scaled away from its design (E_df^b, Eq. 4)</source>
        <translation type="vanished">Wie stark die Basis gegenüber ihrem Entwurf skaliert ist (E_df^b, Gl. 4)</translation>
    </message>
    <message>
        <source>Registration</source>
        <translation type="vanished">Registrierung</translation>
    </message>
    <message>
        <source>How well the animal&apos;s surface follows the base&apos;s functional zones (E_reg, Eq. 5)</source>
        <translation type="vanished">Wie gut die Oberfläche des Tiers den Funktionszonen der Basis folgt (E_reg, Gl. 5)</translation>
    </message>
    <message>
        <source>Visual salience</source>
        <translation type="vanished">Visuelle Salienz</translation>
    </message>
    <message>
        <source>How much of the animal&apos;s salient parts stays visible (E_vs, Eq. 6)</source>
        <translation type="vanished">Wie viel von den salienten Teilen des Tiers sichtbar bleibt (E_vs, Gl. 6)</translation>
    </message>
    <message>
        <source>Gash</source>
        <translation type="vanished">Schnittwunde</translation>
    </message>
    <message>
        <source>Penalty for cuts through the animal where base parts leave it (E_gash, Eq. 7)</source>
        <translation type="vanished">Strafterm für Schnitte durch das Tier, wo Teile der Basis es verlassen (E_gash, Gl. 7)</translation>
    </message>
    <message>
        <source>Binding the deformer and the energy terms…</source>
        <translation>Verformer und Energieterme werden gebunden …</translation>
    </message>
    <message>
        <source>Evaluating the energy terms…</source>
        <translation>Die Energieterme werden ausgewertet …</translation>
    </message>
    <message>
        <source>must not be empty</source>
        <translation>darf nicht leer sein</translation>
    </message>
    <message>
        <source>expected &quot;library&quot; or &quot;file&quot;</source>
        <translation>„library“ oder „file“ erwartet</translation>
    </message>
    <message>
        <source>cannot load %1: %2</source>
        <translation>%1 kann nicht geladen werden: %2</translation>
    </message>
    <message>
        <source>expected &quot;base&quot; or &quot;animal&quot;</source>
        <translation>„base“ oder „animal“ erwartet</translation>
    </message>
    <message>
        <source>expected an axis such as &quot;+y&quot; or &quot;-z&quot;</source>
        <translation>Achse wie „+y“ oder „-z“ erwartet</translation>
    </message>
    <message>
        <source>has %1 entries but the mesh has %2 faces (did the mesh file change?)</source>
        <translation>hat %1 Einträge, aber das Netz hat %2 Flächen (wurde die Netzdatei geändert?)</translation>
    </message>
    <message>
        <source>expected a segment id &gt;= 0</source>
        <translation>Segmentnummer &gt;= 0 erwartet</translation>
    </message>
    <message>
        <source>segment %1 appears twice</source>
        <translation>Segment %1 kommt doppelt vor</translation>
    </message>
    <message>
        <source>face %1 does not exist (the mesh has %2 faces)</source>
        <translation>Fläche %1 existiert nicht (das Netz hat %2 Flächen)</translation>
    </message>
    <message>
        <source>refers to shape &quot;%1&quot;, which the project does not have</source>
        <translation>verweist auf die Form „%1“, die das Projekt nicht enthält</translation>
    </message>
    <message>
        <source>expected a non-negative integer in a string</source>
        <translation>nichtnegative ganze Zahl in einer Zeichenkette erwartet</translation>
    </message>
    <message>
        <source>expected an object</source>
        <translation>Objekt erwartet</translation>
    </message>
    <message>
        <source>must not be negative</source>
        <translation>darf nicht negativ sein</translation>
    </message>
    <message>
        <source>vertex %1 is not finite</source>
        <translation>Eckpunkt %1 ist nicht endlich</translation>
    </message>
    <message>
        <source>face %1 refers to vertex %2 (the mesh has %3)</source>
        <translation>Fläche %1 verweist auf Eckpunkt %2 (das Netz hat %3)</translation>
    </message>
    <message>
        <source>project</source>
        <translation>Projekt</translation>
    </message>
    <message>
        <source>not a Zoomorph project (invalid JSON at byte %1: %2)</source>
        <translation>kein Zoomorph-Projekt (ungültiges JSON bei Byte %1: %2)</translation>
    </message>
    <message>
        <source>not a Zoomorph project (the JSON is not an object)</source>
        <translation>kein Zoomorph-Projekt (das JSON ist kein Objekt)</translation>
    </message>
    <message>
        <source>not a Zoomorph project (expected &quot;%1&quot;)</source>
        <translation>kein Zoomorph-Projekt („%1“ erwartet)</translation>
    </message>
    <message>
        <source>the project was written by a newer Zoomorph (project format version %1; this version reads up to %2). Update Zoomorph to open it.</source>
        <translation>Das Projekt wurde von einem neueren Zoomorph geschrieben (Projektformat-Version %1; diese Version liest bis %2). Aktualisieren Sie Zoomorph, um es zu öffnen.</translation>
    </message>
    <message>
        <source>unknown project format version %1</source>
        <translation>unbekannte Projektformat-Version %1</translation>
    </message>
    <message>
        <source>id &quot;%1&quot; appears twice</source>
        <translation>Kennung „%1“ kommt doppelt vor</translation>
    </message>
    <message>
        <source>weights must not be negative</source>
        <translation>Gewichte dürfen nicht negativ sein</translation>
    </message>
    <message>
        <source>no such file</source>
        <translation>Datei nicht vorhanden</translation>
    </message>
    <message>
        <source>%1 polygons were triangulated</source>
        <translation>%1 Polygone wurden trianguliert</translation>
    </message>
    <message>
        <source>no segmentation found: all faces are in one segment &quot;whole&quot; (paint faces to split it)</source>
        <translation>keine Segmentierung gefunden: alle Flächen sind in einem Segment „whole“ (malen Sie Flächen, um es zu teilen)</translation>
    </message>
    <message>
        <source>%1: unknown error</source>
        <translation>%1: unbekannter Fehler</translation>
    </message>
    <message>
        <source>Meshes (%1)</source>
        <translation>Netze (%1)</translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation>Alle Dateien (*)</translation>
    </message>
    <message>
        <source>base segment %1: removed by the user</source>
        <translation>Basissegment %1: vom Benutzer entfernt</translation>
    </message>
    <message>
        <source>base segment %1: removed automatically (covered by animal segment %2, no gash, neighbours overlapped)</source>
        <translation>Basissegment %1: automatisch entfernt (ersetzt durch Tiersegment %2, keine Schnittwunde, Nachbarn überlappt)</translation>
    </message>
    <message>
        <source>no corresponding animal segment</source>
        <translation>kein zugeordnetes Tiersegment</translation>
    </message>
    <message>
        <source>removing it would reveal a gash (%1 voxels)</source>
        <translation>Entfernen würde eine Schnittwunde freilegen (%1 Voxel)</translation>
    </message>
    <message>
        <source>adjacent segments not overlapped: %1</source>
        <translation>nicht überlappte Nachbarsegmente: %1</translation>
    </message>
    <message>
        <source>base segment %1: kept (%2)</source>
        <translation>Basissegment %1: behalten (%2)</translation>
    </message>
    <message>
        <source>conditions not met</source>
        <translation>Bedingungen nicht erfüllt</translation>
    </message>
    <message>
        <source>Evaluating the controlled configuration…</source>
        <translation>Werte die gesteuerte Konfiguration aus…</translation>
    </message>
    <message>
        <source>Refining from search node %1…</source>
        <translation>Verfeinere ab Suchknoten %1…</translation>
    </message>
    <message>
        <source>Attachment</source>
        <translation type="vanished">Zusammenhalt</translation>
    </message>
    <message>
        <source>Keeps the animal attached to the base so the merged object is one piece</source>
        <translation type="vanished">Hält das Tier mit der Basis verbunden, damit das verschmolzene Objekt aus einem Stück besteht</translation>
    </message>
    <message>
        <source>Refining%4: generation %1 of at most %2, E = %3</source>
        <translation>Verfeinerung%4: Generation %1 von höchstens %2, E = %3</translation>
    </message>
    <message>
        <source>Searching%3: %1 of %2 candidates</source>
        <translation>Suche%3: %1 von %2 Kandidaten</translation>
    </message>
    <message>
        <source>Designing animal %1 of %2 (%3) against the deformed base…</source>
        <translation>Tier %1 von %2 (%3) wird gegen die verformte Basis entworfen…</translation>
    </message>
    <message>
        <source>expected three numbers</source>
        <translation>drei Zahlen erwartet</translation>
    </message>
    <message>
        <source>expected finite numbers</source>
        <translation>endliche Zahlen erwartet</translation>
    </message>
    <message>
        <source>Finding the skeleton (mean curvature flow)…</source>
        <translation>Skelett wird bestimmt (Mean Curvature Flow)…</translation>
    </message>
    <message>
        <source>Estimating the upright…</source>
        <translation>Aufrichtung wird geschätzt…</translation>
    </message>
    <message>
        <source>Segmenting (shape diameter function)…</source>
        <translation>Segmentierung (Shape Diameter Function)…</translation>
    </message>
    <message>
        <source>Naming the segments, suggesting labels and salience…</source>
        <translation>Segmente werden benannt, Labels und Salienz vorgeschlagen…</translation>
    </message>
    <message>
        <source>Computing the skinning weights (bone heat)…</source>
        <translation>Skinning-Gewichte werden berechnet (Bone Heat)…</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: the automatic annotation failed (%2)</source>
        <translation>%1: Die automatische Annotation ist fehlgeschlagen (%2)</translation>
    </message>
    <message>
        <source>%1: the automatic annotation failed (unknown error)</source>
        <translation>%1: Die automatische Annotation ist fehlgeschlagen (unbekannter Fehler)</translation>
    </message>
    <message>
        <source>a loose fragment of %1 faces: removed after the merge</source>
        <translation>ein loses Fragment aus %1 Flächen: nach dem Verschmelzen entfernt</translation>
    </message>
    <message>
        <source>role %1 and category &quot;%2&quot; from %3</source>
        <translation>Rolle %1 und Kategorie „%2“ aus %3</translation>
    </message>
    <message>
        <source>%1 was not used: %2</source>
        <translation>%1 wurde nicht verwendet: %2</translation>
    </message>
    <message>
        <source>expected three lattice sizes</source>
        <translation>drei Gittergrößen erwartet</translation>
    </message>
    <message>
        <source>expected a lattice size from 2 to 64</source>
        <translation>eine Gittergröße von 2 bis 64 erwartet</translation>
    </message>
    <message>
        <source>expected &quot;lbs&quot; or &quot;ffd&quot;</source>
        <translation>„lbs“ oder „ffd“ erwartet</translation>
    </message>
    <message>
        <source>expected 2 to 100000 joints</source>
        <translation>2 bis 100000 Gelenke erwartet</translation>
    </message>
    <message>
        <source>joint %1 is not finite</source>
        <translation>Gelenk %1 ist nicht endlich</translation>
    </message>
    <message>
        <source>expected at least one bone</source>
        <translation>mindestens ein Knochen erwartet</translation>
    </message>
    <message>
        <source>expected [parent, child]</source>
        <translation>[Eltern, Kind] erwartet</translation>
    </message>
    <message>
        <source>joins joints %1 and %2 (the skeleton has %3)</source>
        <translation>verbindet die Gelenke %1 und %2 (das Skelett hat %3)</translation>
    </message>
    <message>
        <source>are %1 × %2 but the mesh has %3 vertices and the skeleton %4 bones (did the mesh file change?)</source>
        <translation>sind %1 × %2, aber das Netz hat %3 Ecken und das Skelett %4 Knochen (wurde die Netzdatei geändert?)</translation>
    </message>
    <message>
        <source>weight %1 is not finite</source>
        <translation>Gewicht %1 ist nicht endlich</translation>
    </message>
</context>
<context>
    <name>zm::doc::DesignSession</name>
    <message>
        <source>rigid placement (no segment pairs)</source>
        <translation>starre Platzierung (keine Segmentpaare)</translation>
    </message>
</context>
<context>
    <name>zm::doc::Log</name>
    <message>
        <source>info</source>
        <translation>Info</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>Warnung</translation>
    </message>
    <message>
        <source>error</source>
        <translation>Fehler</translation>
    </message>
</context>
<context>
    <name>zm::doc::Reader</name>
    <message>
        <source>expected an object</source>
        <translation>Objekt erwartet</translation>
    </message>
    <message>
        <source>expected an array</source>
        <translation>Array erwartet</translation>
    </message>
    <message>
        <source>expected a string</source>
        <translation>Zeichenkette erwartet</translation>
    </message>
    <message>
        <source>expected true or false</source>
        <translation>true oder false erwartet</translation>
    </message>
    <message>
        <source>expected a number</source>
        <translation>Zahl erwartet</translation>
    </message>
    <message>
        <source>expected an integer</source>
        <translation>ganze Zahl erwartet</translation>
    </message>
    <message>
        <source>expected a non-negative number or &quot;inf&quot;</source>
        <translation>nichtnegative Zahl oder „inf“ erwartet</translation>
    </message>
    <message>
        <source>is not valid base64</source>
        <translation>ist kein gültiges Base64</translation>
    </message>
    <message>
        <source>holds %1 bytes, expected %2</source>
        <translation>enthält %1 Bytes, erwartet %2</translation>
    </message>
</context>
<context>
    <name>zm::doc::ShapeSource</name>
    <message>
        <source>%1 (default library)</source>
        <translation>%1 (Standardbibliothek)</translation>
    </message>
</context>
<context>
    <name>zm::gui</name>
    <message>
        <source>Open a project (.zoomorph) or a mesh file.</source>
        <translation>Ein Projekt (.zoomorph) oder eine Netzdatei öffnen.</translation>
    </message>
    <message>
        <source>file</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>Use this default-library shape or mesh file as the base.</source>
        <translation>Diese Form der Standardbibliothek oder Netzdatei als Basis verwenden.</translation>
    </message>
    <message>
        <source>name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Use this default-library shape or mesh file as the animal.</source>
        <translation>Diese Form der Standardbibliothek oder Netzdatei als Tier verwenden.</translation>
    </message>
    <message>
        <source>Save a picture of the window to this PNG and exit.</source>
        <translation>Ein Bild des Fensters in diese PNG-Datei speichern und beenden.</translation>
    </message>
    <message>
        <source>Window size, e.g. 1440x900.</source>
        <translation>Fenstergröße, z. B. 1440x900.</translation>
    </message>
    <message>
        <source>WxH</source>
        <translation>BxH</translation>
    </message>
    <message>
        <source>Colour mode: segments, vdr, salience or plain.</source>
        <translation>Farbmodus: segments, vdr, salience oder plain.</translation>
    </message>
    <message>
        <source>mode</source>
        <translation>Modus</translation>
    </message>
    <message>
        <source>Camera: front, side, top or iso.</source>
        <translation>Kamera: front, side, top oder iso.</translation>
    </message>
    <message>
        <source>view</source>
        <translation>Ansicht</translation>
    </message>
    <message>
        <source>Bring this dock to the front: %1.</source>
        <translation>Dieses Dock nach vorn holen: %1.</translation>
    </message>
    <message>
        <source>Evaluate the energy of the base and animal after opening.</source>
        <translation>Nach dem Öffnen die Energie von Basis und Tier auswerten.</translation>
    </message>
    <message>
        <source>Run the design (search, refinement, merge) of the base and animal after opening.</source>
        <translation>Nach dem Öffnen den Entwurf (Suche, Verfeinerung, Verschmelzung) von Basis und Tier starten.</translation>
    </message>
    <message>
        <source>Refinement generations at most for --design.</source>
        <translation>Höchstzahl der Verfeinerungsgenerationen für --design.</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>After everything else (and before --screenshot), save the project to this file.</source>
        <translation>Nach allem anderen (und vor --screenshot) das Projekt in diese Datei speichern.</translation>
    </message>
    <message>
        <source>Do not restore the saved window layout.</source>
        <translation>Das gespeicherte Fensterlayout nicht wiederherstellen.</translation>
    </message>
    <message>
        <source>Also load plugins from this folder.</source>
        <translation>Zusätzlich Plugins aus diesem Ordner laden.</translation>
    </message>
    <message>
        <source>dir</source>
        <translation>Ordner</translation>
    </message>
    <message>
        <source>A project or mesh file to open.</source>
        <translation>Eine zu öffnende Projekt- oder Netzdatei.</translation>
    </message>
    <message>
        <source>--generations expects a number from 0 to 100000</source>
        <translation>--generations erwartet eine Zahl von 0 bis 100000</translation>
    </message>
    <message>
        <source>--size expects WIDTHxHEIGHT, e.g. 1440x900</source>
        <translation>--size erwartet BREITExHÖHE, z. B. 1440x900</translation>
    </message>
    <message>
        <source>--size must be between 320x240 and 8000x8000</source>
        <translation>--size muss zwischen 320x240 und 8000x8000 liegen</translation>
    </message>
    <message>
        <source>--color-mode must be segments, vdr, salience or plain</source>
        <translation>--color-mode muss segments, vdr, salience oder plain sein</translation>
    </message>
    <message>
        <source>--view must be front, side, top or iso</source>
        <translation>--view muss front, side, top oder iso sein</translation>
    </message>
    <message>
        <source>--dock must be one of %1</source>
        <translation>--dock muss eines von %1 sein</translation>
    </message>
    <message>
        <source>After --design: base-shape control with this base stiffness w_df^b (0 to 10).</source>
        <translation>Nach --design: Steuerung der Basisform mit dieser Steifigkeit w_df^b (0 bis 10).</translation>
    </message>
    <message>
        <source>w</source>
        <translation>w</translation>
    </message>
    <message>
        <source>After --design: set an energy weight, TERM=VALUE (repeatable); the dock re-selects from the cached search.</source>
        <translation>Nach --design: ein Energiegewicht setzen, TERM=WERT (wiederholbar); das Dock wählt neu aus der zwischengespeicherten Suche.</translation>
    </message>
    <message>
        <source>term=w</source>
        <translation>term=w</translation>
    </message>
    <message>
        <source>--base-stiffness expects a number from 0 to 10</source>
        <translation>--base-stiffness erwartet eine Zahl von 0 bis 10</translation>
    </message>
    <message>
        <source>--weight expects TERM=VALUE with a value from 0 to 10, e.g. registration=2.5</source>
        <translation>--weight erwartet TERM=WERT mit einem Wert von 0 bis 10, z. B. registration=2.5</translation>
    </message>
    <message>
        <source>--base-stiffness and --weight need --design</source>
        <translation>--base-stiffness und --weight benötigen --design</translation>
    </message>
    <message>
        <source>User-interface language: system, en, de or zh_CN.</source>
        <translation>Sprache der Benutzeroberfläche: system, en, de oder zh_CN.</translation>
    </message>
    <message>
        <source>code</source>
        <translation>Code</translation>
    </message>
</context>
<context>
    <name>zm::gui::BatchDock</name>
    <message>
        <source>Batch</source>
        <translation>Stapel</translation>
    </message>
    <message>
        <source>No batch open (File ▸ Open Batch…)</source>
        <translation>Kein Stapel geöffnet (Datei ▸ Stapel öffnen…)</translation>
    </message>
    <message>
        <source>Sort by %1</source>
        <translation>Nach %1 sortieren</translation>
    </message>
    <message>
        <source>%1: no batch manifest (batch.json) there</source>
        <translation>%1: dort gibt es kein Stapel-Manifest (batch.json)</translation>
    </message>
    <message>
        <source>%1: %2 pairs, %3 done, %4 failed, %5 pending</source>
        <translation>%1: %2 Paare, %3 fertig, %4 fehlgeschlagen, %5 ausstehend</translation>
    </message>
    <message>
        <source>%1
E %2 · kept %3</source>
        <translation>%1
E %2 · erhalten %3</translation>
    </message>
    <message>
        <source>%1
kernel score %2, coincidence %3, intrusion %4
Double-click to open it as a project</source>
        <translation>%1
Kernel-Wert %2, Koinzidenz %3, Eindringen %4
Doppelklick öffnet es als Projekt</translation>
    </message>
    <message>
        <source>%1
%2</source>
        <translation>%1
%2</translation>
    </message>
</context>
<context>
    <name>zm::gui::LanguageSettings</name>
    <message>
        <source>System (%1)</source>
        <translation>System (%1)</translation>
    </message>
    <message>
        <source>The translation %1 could not be loaded (%2).</source>
        <translation>Die Übersetzung %1 konnte nicht geladen werden (%2).</translation>
    </message>
</context>
<context>
    <name>zm::gui::StudioOptions</name>
    <message>
        <source>Zoomorph Studio: computational zoomorphic design (after Duncan et al. 2015).</source>
        <translation>Zoomorph Studio: computergestütztes zoomorphes Design (nach Duncan et al. 2015).</translation>
    </message>
</context>
<context>
    <name>zm::render</name>
    <message>
        <source>OpenGL was disabled with ZOOMORPH_DISABLE_OPENGL.</source>
        <translation>OpenGL wurde mit ZOOMORPH_DISABLE_OPENGL abgeschaltet.</translation>
    </message>
    <message>
        <source>The Qt platform &quot;%1&quot; provides no OpenGL for widgets. Run on a display (or under xvfb-run).</source>
        <translation>Die Qt-Plattform „%1“ bietet kein OpenGL für Widgets. Auf einem Bildschirm (oder unter xvfb-run) ausführen.</translation>
    </message>
    <message>
        <source>No OpenGL context could be created.</source>
        <translation>Es konnte kein OpenGL-Kontext erzeugt werden.</translation>
    </message>
    <message>
        <source>The OpenGL context could not be made current.</source>
        <translation>Der OpenGL-Kontext konnte nicht aktiviert werden.</translation>
    </message>
    <message>
        <source>OpenGL %1.%2 is too old: the viewport needs OpenGL %3.%4 (core profile).</source>
        <translation>OpenGL %1.%2 ist zu alt: Die Ansicht braucht OpenGL %3.%4 (Core-Profil).</translation>
    </message>
</context>
</TS>
