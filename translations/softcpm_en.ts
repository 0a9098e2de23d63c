<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>main</name>
    <message numerus="yes">
        <source>%n session(s) of an earlier run were marked interrupted</source>
        <translation>
            <numerusform>%n session of an earlier run was marked interrupted</numerusform>
            <numerusform>%n sessions of an earlier run were marked interrupted</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>softcpm::MotionPreview</name>
    <message numerus="yes">
        <source>%n cycle(s), %1 of motion; about %2 in all with the checks, the approach and the return to rest.</source>
        <translation>
            <numerusform>%n cycle, %1 of motion; about %2 in all with the checks, the approach and the return to rest.</numerusform>
            <numerusform>%n cycles, %1 of motion; about %2 in all with the checks, the approach and the return to rest.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The plot shows the first %n cycle(s).</source>
        <translation>
            <numerusform>The plot shows the first %n cycle.</numerusform>
            <numerusform>The plot shows the first %n cycles.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>softcpm::Records</name>
    <message numerus="yes">
        <source>%n failed sign-in(s) in a row for &quot;%1&quot;: the next attempt is taken in %2 s.</source>
        <translation>
            <numerusform>%n failed sign-in in a row for &quot;%1&quot;: the next attempt is taken in %2 s.</numerusform>
            <numerusform>%n failed sign-ins in a row for &quot;%1&quot;: the next attempt is taken in %2 s.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>softcpm::SessionSetupPage</name>
    <message numerus="yes">
        <source>%n problem(s) to fix before the start. First: %1</source>
        <translation>
            <numerusform>%n problem to fix before the start. First: %1</numerusform>
            <numerusform>%n problems to fix before the start. First: %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Ready: %n cycle(s), about %1.</source>
        <translation>
            <numerusform>Ready: %n cycle, about %1.</numerusform>
            <numerusform>Ready: %n cycles, about %1.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>softcpm::SessionsPage</name>
    <message numerus="yes">
        <source>Session %1 exported to %2 without %n damaged sample block(s): %3</source>
        <translation>
            <numerusform>Session %1 exported to %2 without %n damaged sample block: %3</numerusform>
            <numerusform>Session %1 exported to %2 without %n damaged sample blocks: %3</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Move the samples of %n session(s) started before %1 into %2? The sessions, their metrics and events stay in the records.</source>
        <translation>
            <numerusform>Move the samples of %n session started before %1 into %2? The session, its metrics and events stay in the records.</numerusform>
            <numerusform>Move the samples of %n sessions started before %1 into %2? The sessions, their metrics and events stay in the records.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n session(s) archived to %1.</source>
        <translation>
            <numerusform>%n session archived to %1.</numerusform>
            <numerusform>%n sessions archived to %1.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>softcpm::TuningPanel</name>
    <message numerus="yes">
        <source>The next session uses the %1 controller with %n changed value(s).</source>
        <translation>
            <numerusform>The next session uses the %1 controller with %n changed value.</numerusform>
            <numerusform>The next session uses the %1 controller with %n changed values.</numerusform>
        </translation>
    </message>
</context>
</TS>
