<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_TW" sourcelanguage="en">
<context>
    <name>FaultText</name>
    <message>
        <source>angle outside the prescribed range</source>
        <translation>角度超出處方範圍</translation>
    </message>
    <message>
        <source>angle outside the machine&apos;s range</source>
        <translation>角度超出機器範圍</translation>
    </message>
    <message>
        <source>speed above the limit</source>
        <translation>速度超過限值</translation>
    </message>
    <message>
        <source>pressure outside its limits</source>
        <translation>壓力超出限值</translation>
    </message>
    <message>
        <source>sensor reading invalid (not a number)</source>
        <translation>感測器讀數無效（非數值）</translation>
    </message>
    <message>
        <source>sensor reading outside its span</source>
        <translation>感測器讀數超出量程</translation>
    </message>
    <message>
        <source>pressure not following its command (leak or stuck valve)</source>
        <translation>壓力未跟隨指令（洩漏或閥門卡住）</translation>
    </message>
    <message>
        <source>device read error</source>
        <translation>裝置讀取錯誤</translation>
    </message>
    <message>
        <source>device write error</source>
        <translation>裝置寫入錯誤</translation>
    </message>
    <message>
        <source>device too slow (timeout)</source>
        <translation>裝置回應過慢（逾時）</translation>
    </message>
    <message>
        <source>control loop overruns</source>
        <translation>控制迴圈超時</translation>
    </message>
    <message>
        <source>user interface not responding</source>
        <translation>使用者介面沒有回應</translation>
    </message>
    <message>
        <source>patient stop button</source>
        <translation>病患停止按鈕</translation>
    </message>
    <message>
        <source>emergency stop by the operator</source>
        <translation>操作者緊急停止</translation>
    </message>
    <message>
        <source>pre-start checks failed</source>
        <translation>啟動前檢查未通過</translation>
    </message>
    <message>
        <source>angle reading not moving while the motion runs (stuck or slipped sensor, or blocked joint)</source>
        <translation>運動進行中角度讀數卻不變（感測器卡住或滑脫，或關節受阻）</translation>
    </message>
    <message>
        <source>the device refused a request (Modbus exception)</source>
        <translation>裝置拒絕了請求（Modbus 例外）</translation>
    </message>
    <message>
        <source>no reply from the device in time</source>
        <translation>裝置未及時回應</translation>
    </message>
    <message>
        <source>connection to the device lost</source>
        <translation>與裝置的連線中斷</translation>
    </message>
    <message>
        <source>the device reports a fault</source>
        <translation>裝置回報故障</translation>
    </message>
    <message>
        <source>DAQ card error (Comedi)</source>
        <translation>資料擷取卡錯誤（Comedi）</translation>
    </message>
    <message>
        <source>muscles at full pressure but the joint does not move (blocked joint or a stop)</source>
        <translation>肌肉已達全壓但關節不動（關節受阻或抵達止擋）</translation>
    </message>
    <message>
        <source>joint not following the planned motion</source>
        <translation>關節未跟隨規劃的運動</translation>
    </message>
</context>
<context>
    <name>SessionReport</name>
    <message>
        <source>session %1 does not exist</source>
        <translation>療程 %1 不存在</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>（無）</translation>
    </message>
    <message>
        <source>SoftCPM session report</source>
        <translation>SoftCPM 療程報告</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>第 %1 頁，共 %2 頁</translation>
    </message>
    <message>
        <source>Page %1</source>
        <translation>第 %1 頁</translation>
    </message>
    <message>
        <source>Time in motion</source>
        <translation>運動時間</translation>
    </message>
    <message>
        <source>Cycles completed</source>
        <translation>完成的循環數</translation>
    </message>
    <message>
        <source>Smallest angle</source>
        <translation>最小角度</translation>
    </message>
    <message>
        <source>Largest angle</source>
        <translation>最大角度</translation>
    </message>
    <message>
        <source>Range of motion reached</source>
        <translation>達到的活動範圍</translation>
    </message>
    <message>
        <source>Tracking error (RMS)</source>
        <translation>追蹤誤差（均方根）</translation>
    </message>
    <message>
        <source>Largest tracking error</source>
        <translation>最大追蹤誤差</translation>
    </message>
    <message>
        <source>Peak load torque</source>
        <translation>峰值負載扭矩</translation>
    </message>
    <message>
        <source>Mean load torque (absolute)</source>
        <translation>平均負載扭矩（絕對值）</translation>
    </message>
    <message>
        <source>Reversals on load</source>
        <translation>負載反轉次數</translation>
    </message>
    <message>
        <source>Patient stops</source>
        <translation>病患停止次數</translation>
    </message>
    <message>
        <source>Faults</source>
        <translation>故障</translation>
    </message>
    <message>
        <source>Samples (1 kHz)</source>
        <translation>樣本（1 kHz）</translation>
    </message>
    <message>
        <source>Final state</source>
        <translation>最終狀態</translation>
    </message>
    <message>
        <source>This session had no therapy plan.</source>
        <translation>此療程沒有治療計畫。</translation>
    </message>
    <message>
        <source>range %1 to %2, %3</source>
        <translation>範圍 %1 至 %2，%3</translation>
    </message>
    <message>
        <source>Plan step %1 of %2: %3.</source>
        <translation>計畫步驟 %1／%2：%3。</translation>
    </message>
    <message>
        <source>The first session of the plan (its start settings).</source>
        <translation>計畫的第一次療程（其起始設定）。</translation>
    </message>
    <message>
        <source>Widened from the range session %1 reached.</source>
        <translation>由療程 %1 實際達到的範圍擴大。</translation>
    </message>
    <message>
        <source>The plan&apos;s goal, reached before.</source>
        <translation>計畫的目標，先前已達到。</translation>
    </message>
    <message>
        <source>reverse on load</source>
        <translation>受阻反轉</translation>
    </message>
    <message>
        <source>a patient stop</source>
        <translation>病患停止</translation>
    </message>
    <message>
        <source>it did not complete</source>
        <translation>未完成</translation>
    </message>
    <message>
        <source>Held at the settings of session %1 (%2).</source>
        <translation>維持療程 %1 的設定（%2）。</translation>
    </message>
    <message>
        <source>The therapist changed the proposal: the session ran %1.</source>
        <translation>治療師變更了建議：療程以 %1 執行。</translation>
    </message>
    <message>
        <source>The therapist accepted the proposal.</source>
        <translation>治療師接受了建議。</translation>
    </message>
    <message>
        <source>Completed as planned.</source>
        <translation>依計畫完成。</translation>
    </message>
    <message>
        <source>Stopped before the plan was completed.</source>
        <translation>在計畫完成前停止。</translation>
    </message>
    <message>
        <source>Interrupted: the program ended while the session was recorded; the record ends with the last samples saved.</source>
        <translation>中斷：程式在記錄療程時結束；紀錄止於最後儲存的樣本。</translation>
    </message>
    <message>
        <source>Still running when this report was written.</source>
        <translation>撰寫本報告時仍在進行中。</translation>
    </message>
    <message>
        <source>Aborted at %1 s of session time: %2.</source>
        <translation>於療程時間 %1 秒中止：%2。</translation>
    </message>
    <message>
        <source>Measured %1, limit %2.</source>
        <translation>量測值 %1，限制 %2。</translation>
    </message>
    <message>
        <source>Measured %1.</source>
        <translation>量測值 %1。</translation>
    </message>
    <message>
        <source>The machine went to the safe state.</source>
        <translation>機器已進入安全狀態。</translation>
    </message>
    <message>
        <source>Aborted: the machine went to the safe state (no fault event recorded).</source>
        <translation>已中止：機器已進入安全狀態（未記錄故障事件）。</translation>
    </message>
    <message>
        <source>Patient %1: %2</source>
        <translation>病患 %1：%2</translation>
    </message>
    <message>
        <source>No patient (simulation training)</source>
        <translation>無病患（模擬訓練）</translation>
    </message>
    <message>
        <source>Session %1, %2</source>
        <translation>療程 %1，%2</translation>
    </message>
    <message>
        <source>Session %1, %2, started %3</source>
        <translation>療程 %1，%2，開始於 %3</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>療程</translation>
    </message>
    <message>
        <source> (SIMULATION)</source>
        <translation>（模擬）</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>狀態</translation>
    </message>
    <message>
        <source>Started (wall clock)</source>
        <translation>開始（時鐘時間）</translation>
    </message>
    <message>
        <source>Ended (wall clock)</source>
        <translation>結束（時鐘時間）</translation>
    </message>
    <message>
        <source>Session time (simulated)</source>
        <translation>療程時間（模擬）</translation>
    </message>
    <message>
        <source>Wall-clock time</source>
        <translation>實際經過時間</translation>
    </message>
    <message>
        <source>Duration (wall clock)</source>
        <translation>持續時間（時鐘時間）</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>取樣數</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>裝置</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>工作站</translation>
    </message>
    <message>
        <source>User</source>
        <translation>使用者</translation>
    </message>
    <message>
        <source>Program version</source>
        <translation>程式版本</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>病患</translation>
    </message>
    <message>
        <source>Record number</source>
        <translation>病歷號碼</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>姓名</translation>
    </message>
    <message>
        <source>Date of birth</source>
        <translation>出生日期</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>關節</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>側別</translation>
    </message>
    <message>
        <source>Notes: %1</source>
        <translation>備註：%1</translation>
    </message>
    <message>
        <source>No patient: a simulation training session.</source>
        <translation>無病患：模擬訓練療程。</translation>
    </message>
    <message>
        <source>Prescription</source>
        <translation>處方</translation>
    </message>
    <message>
        <source>Range</source>
        <translation>活動範圍</translation>
    </message>
    <message>
        <source>%1 to %2</source>
        <translation>%1 至 %2</translation>
    </message>
    <message>
        <source>Maximum speed</source>
        <translation>最高速度</translation>
    </message>
    <message>
        <source>Session time</source>
        <translation>療程時間</translation>
    </message>
    <message>
        <source>Valid from</source>
        <translation>生效日期</translation>
    </message>
    <message>
        <source>No prescription on record; the session&apos;s limits: %1 to %2, at most %3.</source>
        <translation>無處方紀錄；療程限制：%1 至 %2，最多 %3。</translation>
    </message>
    <message>
        <source>Therapy plan</source>
        <translation>治療計畫</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>結果</translation>
    </message>
    <message>
        <source>CPM settings</source>
        <translation>CPM 設定</translation>
    </message>
    <message>
        <source>Controller %1%2</source>
        <translation>控制器 %1%2</translation>
    </message>
    <message>
        <source> (gain set &quot;%1&quot;)</source>
        <translation>（增益組「%1」）</translation>
    </message>
    <message>
        <source>Tracking and pressures</source>
        <translation>追蹤與壓力</translation>
    </message>
    <message>
        <source>session time, simulated (s)</source>
        <translation>療程時間，模擬（秒）</translation>
    </message>
    <message>
        <source>session time (s)</source>
        <translation>療程時間（秒）</translation>
    </message>
    <message>
        <source>Angle and reference</source>
        <translation>角度與參考值</translation>
    </message>
    <message>
        <source>angle (°)</source>
        <translation>角度（°）</translation>
    </message>
    <message>
        <source>reference</source>
        <translation>參考值</translation>
    </message>
    <message>
        <source>measured angle</source>
        <translation>量測角度</translation>
    </message>
    <message>
        <source>Tracking error</source>
        <translation>追蹤誤差</translation>
    </message>
    <message>
        <source>error (°)</source>
        <translation>誤差（°）</translation>
    </message>
    <message>
        <source>angle - reference</source>
        <translation>角度 - 參考值</translation>
    </message>
    <message>
        <source>Muscle pressures</source>
        <translation>肌肉壓力</translation>
    </message>
    <message>
        <source>pressure (bar)</source>
        <translation>壓力 (bar)</translation>
    </message>
    <message>
        <source>muscle A</source>
        <translation>肌肉 A</translation>
    </message>
    <message>
        <source>muscle B</source>
        <translation>肌肉 B</translation>
    </message>
    <message>
        <source>Events (%1)</source>
        <translation>事件 (%1)</translation>
    </message>
    <message>
        <source>Times are session time from the start, simulated (faster than the wall clock).</source>
        <translation>時間為自開始起的療程時間，模擬（比時鐘快）。</translation>
    </message>
    <message>
        <source>Times are session time from the start.</source>
        <translation>時間為自開始起的療程時間。</translation>
    </message>
    <message>
        <source>time</source>
        <translation>時間</translation>
    </message>
    <message>
        <source>event</source>
        <translation>事件</translation>
    </message>
    <message>
        <source>cause</source>
        <translation>原因</translation>
    </message>
    <message>
        <source>state</source>
        <translation>狀態</translation>
    </message>
    <message>
        <source>value</source>
        <translation>數值</translation>
    </message>
    <message>
        <source>limit</source>
        <translation>限值</translation>
    </message>
    <message>
        <source>ch.</source>
        <translation>通道</translation>
    </message>
    <message>
        <source>detail</source>
        <translation>詳細資訊</translation>
    </message>
    <message>
        <source>SoftCPM session %1</source>
        <translation>SoftCPM 療程 %1</translation>
    </message>
    <message>
        <source>the PDF report needs a QApplication (Qwt plots are widgets)</source>
        <translation>PDF 報告需要 QApplication（Qwt 圖表為 widget）</translation>
    </message>
    <message>
        <source>%1: the PDF cannot be started</source>
        <translation>%1：無法開始產生 PDF</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message numerus="yes">
        <source>%n session(s) of an earlier run were marked interrupted</source>
        <translation>
            <numerusform>先前執行的 %n 個療程已標記為中斷</numerusform>
        </translation>
    </message>
    <message>
        <source>cannot write %1</source>
        <translation>無法寫入 %1</translation>
    </message>
    <message>
        <source>the demo session did not start: %1</source>
        <translation>示範療程未能啟動：%1</translation>
    </message>
    <message>
        <source>SoftCPM control station.</source>
        <translation>SoftCPM 控制站。</translation>
    </message>
    <message>
        <source>location</source>
        <translation>位置</translation>
    </message>
    <message>
        <source>sim, modbus://HOST:PORT or comedi:/dev/comediN (default: the setting device/spec, else sim).</source>
        <translation>sim、modbus://HOST:PORT 或 comedi:/dev/comediN（預設：設定 device/spec，否則為 sim）。</translation>
    </message>
    <message>
        <source>device</source>
        <translation>裝置</translation>
    </message>
    <message>
        <source>Device config file with the calibration (default: the setting device/config_path, else %1).</source>
        <translation>含校正資料的裝置設定檔（預設：設定 device/config_path，否則為 %1）。</translation>
    </message>
    <message>
        <source>file</source>
        <translation>file</translation>
    </message>
    <message>
        <source>Virtual time instead of the real-time loop (tests).</source>
        <translation>以虛擬時間取代即時迴圈（測試用）。</translation>
    </message>
    <message>
        <source>Log in as &lt;login&gt; with the password in SOFTCPM_PASSWORD (no login dialog).</source>
        <translation>以 &lt;login&gt; 身分登入，密碼取自 SOFTCPM_PASSWORD（不顯示登入對話框）。</translation>
    </message>
    <message>
        <source>login</source>
        <translation>login</translation>
    </message>
    <message>
        <source>Save the window to &lt;file&gt; after --after-ms and exit.</source>
        <translation>在 --after-ms 之後將視窗存成 &lt;file&gt; 並結束。</translation>
    </message>
    <message>
        <source>With --screenshot: wait &lt;ms&gt; (default 4000).</source>
        <translation>搭配 --screenshot：等待 &lt;ms&gt; 毫秒（預設 4000）。</translation>
    </message>
    <message>
        <source>ms</source>
        <translation>ms</translation>
    </message>
    <message>
        <source>Demo database and simulated session; save every main screen into &lt;dir&gt; and exit.</source>
        <translation>使用示範資料庫與模擬療程；將每個主畫面存入 &lt;dir&gt; 後結束。</translation>
    </message>
    <message>
        <source>dir</source>
        <translation>dir</translation>
    </message>
    <message>
        <source>cannot create a temporary folder for the demo database</source>
        <translation>無法為示範資料庫建立暫存資料夾</translation>
    </message>
    <message>
        <source>SoftCPM — records</source>
        <translation>SoftCPM — 紀錄</translation>
    </message>
    <message>
        <source>The records database %1 cannot be used: %2</source>
        <translation>無法使用紀錄資料庫 %1：%2</translation>
    </message>
    <message>
        <source>SoftCPM — device</source>
        <translation>SoftCPM — 裝置</translation>
    </message>
    <message>
        <source>cannot create the demo records: %1</source>
        <translation>無法建立示範紀錄：%1</translation>
    </message>
    <message>
        <source>cannot create %1</source>
        <translation>無法建立 %1</translation>
    </message>
    <message>
        <source>--user %1: wrong user name or password (SOFTCPM_PASSWORD)</source>
        <translation>--user %1：使用者名稱或密碼錯誤（SOFTCPM_PASSWORD）</translation>
    </message>
    <message>
        <source>--after-ms needs a number of milliseconds &gt;= 0</source>
        <translation>--after-ms 需要 &gt;= 0 的毫秒數</translation>
    </message>
    <message>
        <source>Records database: an existing SQLite file or postgresql://USER@HOST:PORT/DB, the password from PGPASSWORD, ~/.pgpass or a service file (default: the setting records/location, else %1).</source>
        <translation>紀錄資料庫：既有的 SQLite 檔案或 postgresql://USER@HOST:PORT/DB，密碼取自 PGPASSWORD、~/.pgpass 或服務檔（預設：設定 records/location，否則 %1）。</translation>
    </message>
    <message>
        <source>Create the SQLite file given with --db when it does not exist (otherwise a missing file is refused).</source>
        <translation>若 --db 指定的 SQLite 檔案不存在則建立（否則拒絕不存在的檔案）。</translation>
    </message>
    <message>
        <source>Updating the records database: %1</source>
        <translation>正在更新紀錄資料庫：%1</translation>
    </message>
</context>
<context>
    <name>softcpm::AppRigFactory</name>
    <message>
        <source>Unknown simulated patient &apos;%1&apos;.</source>
        <translation>未知的模擬病患「%1」。</translation>
    </message>
    <message>
        <source>%1 cannot be read, so the calibration was not saved: %2</source>
        <translation>無法讀取 %1，因此未儲存校正：%2</translation>
    </message>
    <message>
        <source>Cannot create the folder %1.</source>
        <translation>無法建立資料夾 %1。</translation>
    </message>
    <message>
        <source>%1 is not calibrated: it has no device file (%2). Calibrate angle and both pressures first.</source>
        <translation>%1 尚未校正：沒有裝置檔（%2）。請先校正角度與兩個壓力。</translation>
    </message>
    <message>
        <source>%1 is not calibrated: %2 has no calibration for %3. Calibrate them first.</source>
        <translation>%1 尚未校正：%2 沒有 %3 的校正。請先校正它們。</translation>
    </message>
    <message>
        <source>The device file cannot be read: %1</source>
        <translation>無法讀取裝置檔：%1</translation>
    </message>
    <message>
        <source>No identified model: the device file %1 does not exist yet.</source>
        <translation>沒有已辨識的模型：裝置檔 %1 尚不存在。</translation>
    </message>
    <message>
        <source>No identified model is stored in %1 yet.</source>
        <translation>%1 中尚未儲存已辨識的模型。</translation>
    </message>
    <message>
        <source>No device file is set, so the model cannot be stored.</source>
        <translation>未設定裝置檔，因此無法儲存模型。</translation>
    </message>
</context>
<context>
    <name>softcpm::AuditPage</name>
    <message>
        <source>&amp;Filter:</source>
        <translation>篩選(&amp;F)：</translation>
    </message>
    <message>
        <source>Any text: a login, a field, a value…</source>
        <translation>任意文字：帳號、欄位、數值…</translation>
    </message>
    <message>
        <source>Filter the audit log</source>
        <translation>篩選稽核紀錄</translation>
    </message>
    <message>
        <source>&amp;Refresh</source>
        <translation>重新整理(&amp;R)</translation>
    </message>
    <message>
        <source>Refresh the audit log</source>
        <translation>重新整理稽核紀錄</translation>
    </message>
    <message>
        <source>When</source>
        <translation>時間</translation>
    </message>
    <message>
        <source>Who</source>
        <translation>使用者</translation>
    </message>
    <message>
        <source>What</source>
        <translation>項目</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>欄位</translation>
    </message>
    <message>
        <source>Old value</source>
        <translation>舊值</translation>
    </message>
    <message>
        <source>New value</source>
        <translation>新值</translation>
    </message>
    <message>
        <source>Audit log</source>
        <translation>稽核紀錄</translation>
    </message>
    <message>
        <source>patient</source>
        <translation>病患</translation>
    </message>
    <message>
        <source>prescription</source>
        <translation>處方</translation>
    </message>
    <message>
        <source>gains</source>
        <translation>控制參數</translation>
    </message>
    <message>
        <source>calibration</source>
        <translation>校正</translation>
    </message>
    <message>
        <source>user</source>
        <translation>使用者</translation>
    </message>
    <message>
        <source>preset</source>
        <translation>預設組</translation>
    </message>
    <message>
        <source>No records database is open.</source>
        <translation>尚未開啟病歷資料庫。</translation>
    </message>
    <message>
        <source>Log in to read the audit log.</source>
        <translation>請登入以檢視稽核紀錄。</translation>
    </message>
    <message>
        <source>%1 #%2</source>
        <translation>%1 #%2</translation>
    </message>
    <message>
        <source>sign-in</source>
        <translation>登入</translation>
    </message>
    <message>
        <source>therapy plan</source>
        <translation>治療計畫</translation>
    </message>
    <message>
        <source>plan step</source>
        <translation>計畫步驟</translation>
    </message>
    <message>
        <source>gain set</source>
        <translation>增益組</translation>
    </message>
    <message>
        <source>identified model</source>
        <translation>已辨識模型</translation>
    </message>
</context>
<context>
    <name>softcpm::BodePlot</name>
    <message>
        <source>No loop to show: identify the machine or load a model, then tune.</source>
        <translation>沒有可顯示的迴路：請先辨識機器或載入模型，再進行調校。</translation>
    </message>
    <message>
        <source>%1: phase margin %2 deg at %3 Hz (gain crossover)</source>
        <translation>%1：相位裕度 %2 度，於 %3 Hz（增益交越）</translation>
    </message>
    <message>
        <source>gain margin %1 dB at %2 Hz (phase crossover)</source>
        <translation>增益裕度 %1 dB，於 %2 Hz（相位交越）</translation>
    </message>
    <message>
        <source>|L| (dB)</source>
        <translation>|L|（dB）</translation>
    </message>
    <message>
        <source>Phase of L (deg)</source>
        <translation>L 的相位（度）</translation>
    </message>
    <message>
        <source>Frequency (Hz)</source>
        <translation>頻率（Hz）</translation>
    </message>
    <message>
        <source>Open loop of %1</source>
        <translation>%1 的開迴路</translation>
    </message>
    <message>
        <source>Open loop (Bode plot)</source>
        <translation>開迴路（波德圖）</translation>
    </message>
    <message>
        <source>Loop magnitude</source>
        <translation>迴路幅值</translation>
    </message>
    <message>
        <source>Loop phase</source>
        <translation>迴路相位</translation>
    </message>
    <message>
        <source>magnitude</source>
        <translation>幅值</translation>
    </message>
    <message>
        <source>phase</source>
        <translation>相位</translation>
    </message>
    <message>
        <source>PM %1 deg</source>
        <translation>相位裕度 %1 度</translation>
    </message>
    <message>
        <source>GM %1 dB</source>
        <translation>增益裕度 %1 dB</translation>
    </message>
    <message>
        <source>crossover %1 Hz</source>
        <translation>交越 %1 Hz</translation>
    </message>
</context>
<context>
    <name>softcpm::CalibrationWizard</name>
    <message>
        <source>A session is starting: calibration stopped and the device released.</source>
        <translation>療程即將開始：已停止校正並釋放裝置。</translation>
    </message>
    <message>
        <source>Calibration needs the engineer role.</source>
        <translation>校正需要工程師角色。</translation>
    </message>
    <message>
        <source>A session is running: calibrate when it has ended (the device is in use).</source>
        <translation>療程進行中：請於療程結束後再校正（裝置使用中）。</translation>
    </message>
    <message>
        <source>The device cannot be opened: %1</source>
        <translation>無法開啟裝置：%1</translation>
    </message>
    <message>
        <source>%1 has no raw analog inputs to calibrate.</source>
        <translation>%1 沒有可校正的原始類比輸入。</translation>
    </message>
    <message>
        <source>Capturing: keep the channel still...</source>
        <translation>擷取中：請保持通道穩定不動...</translation>
    </message>
    <message>
        <source>The device gave no raw reading; the capture was abandoned.</source>
        <translation>裝置未傳回原始讀數；已放棄擷取。</translation>
    </message>
    <message>
        <source>Captured %1 V (mean of %2 readings, spread %3 V) at %4 %5.</source>
        <translation>已於 %4 %5 擷取 %1 V（%2 筆讀數平均，離散 %3 V）。</translation>
    </message>
    <message>
        <source>Device: not open</source>
        <translation>裝置：未開啟</translation>
    </message>
    <message>
        <source>Now: %1 V
(%2 %3 with the calibration in use)</source>
        <translation>目前：%1 V
（以現用校正為 %2 %3）</translation>
    </message>
    <message>
        <source>&lt;b&gt;Channel:&lt;/b&gt; %1&lt;br&gt;&lt;b&gt;In use:&lt;/b&gt; %2 = %3 × V %4 %5</source>
        <translation>&lt;b&gt;通道：&lt;/b&gt;%1&lt;br&gt;&lt;b&gt;現用：&lt;/b&gt;%2 = %3 × V %4 %5</translation>
    </message>
    <message>
        <source>Capture both points first.</source>
        <translation>請先擷取兩個點。</translation>
    </message>
    <message>
        <source>No calibration from these points: %1.</source>
        <translation>無法由這些點求得校正：%1。</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;b&gt;New:&lt;/b&gt; %1 = %2 × V %3 %4</source>
        <translation>&lt;br&gt;&lt;b&gt;新：&lt;/b&gt;%1 = %2 × V %3 %4</translation>
    </message>
    <message>
        <source>&lt;br&gt;At point 1 (%1 V) the old calibration reads %2 %3, the new %4 %3.</source>
        <translation>&lt;br&gt;在點 1（%1 V）舊校正讀數為 %2 %3，新校正為 %4 %3。</translation>
    </message>
    <message>
        <source>Finish saves it to %1 and records the change in the audit log.</source>
        <translation>按「完成」會將其存入 %1，並將變更記錄於稽核日誌。</translation>
    </message>
    <message>
        <source>The calibration was not saved: %1</source>
        <translation>未儲存校正：%1</translation>
    </message>
    <message>
        <source>The calibration was saved, but the audit log could not be written: %1</source>
        <translation>已儲存校正，但無法寫入稽核日誌：%1</translation>
    </message>
    <message>
        <source>In use for %1: %2 = %3 × V + %4 (from %5)</source>
        <translation>%1 現用：%2 = %3 × V + %4（來自 %5）</translation>
    </message>
    <message>
        <source>Point %1: bring the joint to a known angle (measure it with a goniometer), type it, keep the joint still and press Capture.</source>
        <translation>點 %1：將關節移至已知角度（以量角器量測），輸入該值，保持關節不動後按「擷取」。</translation>
    </message>
    <message>
        <source>Point %1: bring the muscle to a known pressure (read it on a reference gauge), type it and press Capture.</source>
        <translation>點 %1：將肌肉調至已知壓力（由參考壓力計讀取），輸入該值後按「擷取」。</translation>
    </message>
    <message>
        <source>Known &amp;angle:</source>
        <translation>已知角度(&amp;A)：</translation>
    </message>
    <message>
        <source>Known &amp;pressure:</source>
        <translation>已知壓力(&amp;P)：</translation>
    </message>
    <message>
        <source>Known value of point %1</source>
        <translation>點 %1 的已知值</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>校正</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>儲存(&amp;S)</translation>
    </message>
    <message>
        <source>Choose the channel</source>
        <translation>選擇通道</translation>
    </message>
    <message>
        <source>Two-point calibration: the channel is brought to two known values and the raw volts are recorded at each. Take the patient off the machine first.</source>
        <translation>兩點校正：將通道調至兩個已知值，並分別記錄原始電壓。請先讓病患離開機器。</translation>
    </message>
    <message>
        <source>&amp;Angle (potentiometer)</source>
        <translation>角度（電位計）(&amp;A)</translation>
    </message>
    <message>
        <source>Pressure of muscle &amp;a</source>
        <translation>肌肉 a 壓力(&amp;A)</translation>
    </message>
    <message>
        <source>Pressure of muscle &amp;b</source>
        <translation>肌肉 b 壓力(&amp;B)</translation>
    </message>
    <message>
        <source>Angle channel</source>
        <translation>角度通道</translation>
    </message>
    <message>
        <source>Pressure a channel</source>
        <translation>壓力 a 通道</translation>
    </message>
    <message>
        <source>Pressure b channel</source>
        <translation>壓力 b 通道</translation>
    </message>
    <message>
        <source>First point</source>
        <translation>第一點</translation>
    </message>
    <message>
        <source>Second point</source>
        <translation>第二點</translation>
    </message>
    <message>
        <source>&amp;Capture (0.5 s)</source>
        <translation>擷取 (0.5 s)(&amp;C)</translation>
    </message>
    <message>
        <source>Capture point %1</source>
        <translation>擷取點 %1</translation>
    </message>
    <message>
        <source>Capture progress</source>
        <translation>擷取進度</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>結果</translation>
    </message>
    <message>
        <source>&amp;Hold valve commands</source>
        <translation>保持閥門指令(&amp;H)</translation>
    </message>
    <message>
        <source>Writes these two valve pressures continuously, to move the joint to a new angle or set a muscle pressure. Released when unticked or when the wizard closes.</source>
        <translation>持續寫入這兩個閥門壓力，以將關節移至新角度或設定肌肉壓力。取消勾選或關閉精靈時即釋放。</translation>
    </message>
    <message>
        <source>Hold valve commands</source>
        <translation>保持閥門指令</translation>
    </message>
    <message>
        <source>Valve a:</source>
        <translation>閥門 a：</translation>
    </message>
    <message>
        <source>Valve b:</source>
        <translation>閥門 b：</translation>
    </message>
    <message>
        <source>Valve a command</source>
        <translation>閥門 a 指令</translation>
    </message>
    <message>
        <source>Valve b command</source>
        <translation>閥門 b 指令</translation>
    </message>
    <message>
        <source>No calibration from these points: the two raw readings differ by only %1 V; at least %2 V are needed for an accurate line. Move the channel further between the points.</source>
        <translation>無法由這些點求得校正：兩個原始讀數僅相差 %1 V；至少需相差 %2 V 才能得到準確的直線。請加大兩點之間的差距。</translation>
    </message>
    <message>
        <source>Safety stop during calibration: %1 (value %2, limit %3). The valves are in the safe state; check the machine, then open the wizard again.</source>
        <translation>校正期間安全停止：%1（數值 %2，限值 %3）。閥門處於安全狀態；請檢查機器，然後重新開啟精靈。</translation>
    </message>
</context>
<context>
    <name>softcpm::CommissioningPage</name>
    <message>
        <source>Load an identified model</source>
        <translation>載入已辨識的模型</translation>
    </message>
    <message>
        <source>Identified model or device file (*.json)</source>
        <translation>已辨識模型或裝置檔（*.json）</translation>
    </message>
    <message>
        <source>Using the model stored for this machine.</source>
        <translation>使用此機器已儲存的模型。</translation>
    </message>
    <message>
        <source>Choose a tuned controller in the table first.</source>
        <translation>請先在表格中選擇已調校的控制器。</translation>
    </message>
    <message>
        <source>Choose a gain set in the table first.</source>
        <translation>請先在表格中選擇增益組。</translation>
    </message>
    <message>
        <source>Tuning needs the engineer role.</source>
        <translation>調校需要工程師角色。</translation>
    </message>
    <message>
        <source>A tuning is already running.</source>
        <translation>調校已在進行中。</translation>
    </message>
    <message>
        <source>No identified model: identify the machine or load a model file first.</source>
        <translation>沒有已辨識的模型：請先辨識機器或載入模型檔。</translation>
    </message>
    <message>
        <source>Tuning the ASTFC, PID and FSMC on the identified model...</source>
        <translation>正在依已辨識的模型調校 ASTFC、PID 與 FSMC……</translation>
    </message>
    <message>
        <source>Tuning cancelled; nothing changed.</source>
        <translation>調校已取消；沒有任何變更。</translation>
    </message>
    <message>
        <source>Tuning refused: %1</source>
        <translation>調校遭拒：%1</translation>
    </message>
    <message>
        <source>Tuned for a phase margin of at least %1 deg and a gain margin of at least %2 dB. Choose a controller to see its loop, then save it as a gain set.</source>
        <translation>已依至少 %1 度相位裕度與至少 %2 dB 增益裕度調校。選擇控制器以檢視其迴路，再將其儲存為增益組。</translation>
    </message>
    <message>
        <source>Saving gain sets needs the engineer role.</source>
        <translation>儲存增益組需要工程師角色。</translation>
    </message>
    <message>
        <source>No records database: gain sets cannot be saved.</source>
        <translation>沒有紀錄資料庫：無法儲存增益組。</translation>
    </message>
    <message>
        <source>Gain set name: 1 to 100 characters.</source>
        <translation>增益組名稱：1 至 100 個字元。</translation>
    </message>
    <message>
        <source>Nothing tuned for %1: tune first.</source>
        <translation>%1 尚未調校：請先調校。</translation>
    </message>
    <message>
        <source>Gain set not saved: %1</source>
        <translation>增益組未儲存：%1</translation>
    </message>
    <message>
        <source>Gain set &quot;%1&quot; saved for %2 with its predicted margins (phase %3 deg, gain %4 dB).</source>
        <translation>已為 %2 儲存增益組「%1」及其預測裕度（相位 %3 度，增益 %4 dB）。</translation>
    </message>
    <message>
        <source>Changing gains needs the engineer role.</source>
        <translation>變更增益需要工程師角色。</translation>
    </message>
    <message>
        <source>Cannot read the gain sets: %1</source>
        <translation>無法讀取增益組：%1</translation>
    </message>
    <message>
        <source>There is no %1 gain set &quot;%2&quot;.</source>
        <translation>沒有 %1 增益組「%2」。</translation>
    </message>
    <message>
        <source>Not applied: the audit log could not be written: %1</source>
        <translation>未套用：無法寫入稽核日誌：%1</translation>
    </message>
    <message>
        <source>The next session uses the %1 controller with gain set &quot;%2&quot;.</source>
        <translation>下一次療程使用 %1 控制器與增益組「%2」。</translation>
    </message>
    <message>
        <source>Identification needs the engineer role.</source>
        <translation>辨識需要工程師角色。</translation>
    </message>
    <message>
        <source>Model not loaded: %1</source>
        <translation>模型未載入：%1</translation>
    </message>
    <message>
        <source>Model loaded from %1 (for tuning and what-if; the machine&apos;s stored model is unchanged).</source>
        <translation>已從 %1 載入模型（用於調校與假設模擬；機器已儲存的模型不變）。</translation>
    </message>
    <message>
        <source>No identified model. %1</source>
        <translation>沒有已辨識的模型。%1</translation>
    </message>
    <message>
        <source>Valve time constant %1 +/- %2 ms, dead time %3 +/- %4 ms (VAF %5 %)&lt;br&gt;Control gain b %6 +/- %7 deg/s^2/bar (VAF %8 %)&lt;br&gt;Holding map VAF %9 %, friction %10 bar&lt;br&gt;&lt;i&gt;From %11&lt;/i&gt;</source>
        <translation>閥時間常數 %1 ± %2 ms，死區時間 %3 ± %4 ms（VAF %5 %）&lt;br&gt;控制增益 b %6 ± %7 度/秒²/bar（VAF %8 %）&lt;br&gt;保持特性 VAF %9 %，摩擦 %10 bar&lt;br&gt;&lt;i&gt;來源：%11&lt;/i&gt;</translation>
    </message>
    <message>
        <source>not tuned</source>
        <translation>未調校</translation>
    </message>
    <message>
        <source>Model and tuning</source>
        <translation>模型與調校</translation>
    </message>
    <message>
        <source>Gain sets</source>
        <translation>增益組</translation>
    </message>
    <message>
        <source>What-if</source>
        <translation>假設模擬</translation>
    </message>
    <message>
        <source>Identified model of this machine</source>
        <translation>此機器的已辨識模型</translation>
    </message>
    <message>
        <source>&amp;Identify the machine...</source>
        <translation>辨識機器(&amp;I)……</translation>
    </message>
    <message>
        <source>Runs the identification (about a minute, no patient attached) and stores the model in the machine&apos;s device file.</source>
        <translation>執行辨識（約一分鐘，不可連接病患）並將模型儲存於機器的裝置檔。</translation>
    </message>
    <message>
        <source>Load model &amp;file...</source>
        <translation>載入模型檔(&amp;F)……</translation>
    </message>
    <message>
        <source>A model.json from softcpm-cli identify, or another machine&apos;s device file.</source>
        <translation>來自 softcpm-cli identify 的 model.json，或另一部機器的裝置檔。</translation>
    </message>
    <message>
        <source>Use &amp;stored model</source>
        <translation>使用已儲存的模型(&amp;S)</translation>
    </message>
    <message>
        <source>Tuning with margins</source>
        <translation>依裕度調校</translation>
    </message>
    <message>
        <source>&amp;Phase margin at least:</source>
        <translation>相位裕度至少(&amp;P)：</translation>
    </message>
    <message>
        <source>&amp;Gain margin at least:</source>
        <translation>增益裕度至少(&amp;G)：</translation>
    </message>
    <message>
        <source>Motion &amp;period:</source>
        <translation>運動週期(&amp;P)：</translation>
    </message>
    <message>
        <source>Period of the motion the ASTFC&apos;s Fourier terms learn; it sets how many harmonics stay below a fifth of the crossover.</source>
        <translation>ASTFC 傅立葉項學習的運動週期；它決定有多少諧波保持在交越頻率的五分之一以下。</translation>
    </message>
    <message>
        <source>&amp;Tune</source>
        <translation>調校(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>取消(&amp;C)</translation>
    </message>
    <message>
        <source>Tuning progress</source>
        <translation>調校進度</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>控制器</translation>
    </message>
    <message>
        <source>Phase margin (deg)</source>
        <translation>相位裕度（度）</translation>
    </message>
    <message>
        <source>Gain margin (dB)</source>
        <translation>增益裕度（dB）</translation>
    </message>
    <message>
        <source>Crossover (Hz)</source>
        <translation>交越頻率（Hz）</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>參數</translation>
    </message>
    <message>
        <source>Tuned gains</source>
        <translation>已調校的增益</translation>
    </message>
    <message>
        <source>Gain set &amp;name:</source>
        <translation>增益組名稱(&amp;N)：</translation>
    </message>
    <message>
        <source>1 to 100 characters</source>
        <translation>1 至 100 個字元</translation>
    </message>
    <message>
        <source>Save as gain &amp;set</source>
        <translation>儲存為增益組(&amp;S)</translation>
    </message>
    <message>
        <source>Saves the chosen controller&apos;s tuned gains with their predicted margins in the records (audited).</source>
        <translation>將所選控制器的已調校增益及其預測裕度存入紀錄（受稽核）。</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>名稱</translation>
    </message>
    <message>
        <source>Saved</source>
        <translation>儲存時間</translation>
    </message>
    <message>
        <source>Saved gain sets</source>
        <translation>已儲存的增益組</translation>
    </message>
    <message>
        <source>&amp;Use for next session</source>
        <translation>用於下一次療程(&amp;U)</translation>
    </message>
    <message>
        <source>The next session starts with the chosen set (recorded in the audit log). A set saved by hand has no predicted margins: it is checked on the identified model first. Replay it on the What-if tab before using it.</source>
        <translation>下一次療程將以所選增益組開始（記錄於稽核日誌）。手動儲存的增益組沒有預測裕度：會先以已辨識模型檢查。使用前請在「假設模擬」分頁重播。</translation>
    </message>
    <message>
        <source>Commissioning status</source>
        <translation>試運轉狀態</translation>
    </message>
</context>
<context>
    <name>softcpm::ControllerInternalsView</name>
    <message>
        <source>SATURATED</source>
        <translation>飽和</translation>
    </message>
    <message>
        <source>no</source>
        <translation>否</translation>
    </message>
    <message>
        <source>Session state:</source>
        <translation>療程狀態：</translation>
    </message>
    <message>
        <source>Sliding variable s:</source>
        <translation>滑動變數 s：</translation>
    </message>
    <message>
        <source>Boundary layer φ:</source>
        <translation>邊界層 φ：</translation>
    </message>
    <message>
        <source>s/φ:</source>
        <translation>s/φ:</translation>
    </message>
    <message>
        <source>Fourier estimate f̂:</source>
        <translation>傅立葉估計 f̂：</translation>
    </message>
    <message>
        <source>Fuzzy term Cᵀξ:</source>
        <translation>模糊項 Cᵀξ：</translation>
    </message>
    <message>
        <source>Robust term η·sat(s/φ):</source>
        <translation>強健項 η·sat(s/φ)：</translation>
    </message>
    <message>
        <source>Valve saturation:</source>
        <translation>閥門飽和：</translation>
    </message>
    <message>
        <source>The controller is not driving the joint now (no session, checks, pause or safe stop): its internals read zero.</source>
        <translation>控制器目前未驅動關節（無療程、檢查中、暫停或安全停止）：內部數值皆為零。</translation>
    </message>
    <message>
        <source>Fuzzy activations ξ(s) and consequents C</source>
        <translation>模糊激發度 ξ(s) 與後件 C</translation>
    </message>
    <message>
        <source>fuzzy set</source>
        <translation>模糊集合</translation>
    </message>
    <message>
        <source>activation ξ (1)</source>
        <translation>激發度 ξ (1)</translation>
    </message>
    <message>
        <source>consequent C (deg/s²)</source>
        <translation>後件 C (deg/s²)</translation>
    </message>
    <message>
        <source>Fuzzy activations and consequents</source>
        <translation>模糊激發度與後件</translation>
    </message>
    <message>
        <source>activation ξ</source>
        <translation>激發度 ξ</translation>
    </message>
    <message>
        <source>consequent C</source>
        <translation>後件 C</translation>
    </message>
</context>
<context>
    <name>softcpm::DeviceSpec</name>
    <message>
        <source>Device &quot;%1&quot;: [%2] is not an IPv6 address.</source>
        <translation>裝置「%1」：[%2] 不是 IPv6 位址。</translation>
    </message>
    <message>
        <source>Device: the Modbus port must be between 1 and 65535 (got %1).</source>
        <translation>裝置：Modbus 連接埠必須介於 1 至 65535（輸入為 %1）。</translation>
    </message>
    <message>
        <source>Device &quot;%1&quot;: use sim, sim-realtime, modbus://HOST:PORT (HOST a name, an IPv4 address or an IPv6 address in brackets such as [::1]; PORT 1 to 65535) or comedi:/dev/comediN.</source>
        <translation>裝置「%1」：請使用 sim、sim-realtime、modbus://HOST:PORT（HOST 為名稱、IPv4 位址或以方括號括住的 IPv6 位址，例如 [::1]；PORT 為 1 到 65535）或 comedi:/dev/comediN。</translation>
    </message>
</context>
<context>
    <name>softcpm::IdentificationWizard</name>
    <message>
        <source>Holding angles: &quot;%1&quot; is not a number (give 3 to 9 ascending angles in deg, e.g. -15, 0, 15).</source>
        <translation>保持角度：「%1」不是數字（請輸入 3 至 9 個遞增角度，單位度，例如 -15, 0, 15）。</translation>
    </message>
    <message>
        <source>Refused: %1.</source>
        <translation>已拒絕：%1。</translation>
    </message>
    <message>
        <source>Identification needs the engineer role.</source>
        <translation>辨識需要工程師角色。</translation>
    </message>
    <message>
        <source>A session is running: identification needs the machine. Stop the session first.</source>
        <translation>療程進行中：辨識需要使用機器。請先停止療程。</translation>
    </message>
    <message>
        <source>Confirm that no patient is attached to the machine.</source>
        <translation>請確認機器上沒有連接病患。</translation>
    </message>
    <message>
        <source>Identifying: the joint moves between the holding angles with a small excitation; the supervisor watches every tick.</source>
        <translation>辨識中：關節以小幅激勵在各保持角度之間移動；監控器檢查每個週期。</translation>
    </message>
    <message>
        <source>Cancelling: the session stops and ramps down to the safe state...</source>
        <translation>取消中：療程停止並降至安全狀態……</translation>
    </message>
    <message>
        <source>The identification could not start: %1. Nothing was stored.</source>
        <translation>辨識無法開始：%1。未儲存任何內容。</translation>
    </message>
    <message>
        <source>Identified in %1 s of machine time. Next shows the fits.</source>
        <translation>已於 %1 秒機器時間內完成辨識。「下一步」顯示擬合結果。</translation>
    </message>
    <message>
        <source>The run completed but a fit is below its quality: %1. Next shows the fits; nothing will be stored.</source>
        <translation>執行已完成，但有擬合低於其品質要求：%1。「下一步」顯示擬合結果；不會儲存任何內容。</translation>
    </message>
    <message>
        <source>Stopped by a fault: %1</source>
        <translation>因故障而停止：%1</translation>
    </message>
    <message>
        <source>Cancelled: the session stopped and ramped down to the safe state. Nothing was stored.</source>
        <translation>已取消：療程已停止並降至安全狀態。未儲存任何內容。</translation>
    </message>
    <message>
        <source>Valve time constant (ms)</source>
        <translation>閥時間常數（ms）</translation>
    </message>
    <message>
        <source>Valve dead time (ms)</source>
        <translation>閥死區時間（ms）</translation>
    </message>
    <message>
        <source>Control gain b (deg/s^2/bar)</source>
        <translation>控制增益 b（度/秒²/bar）</translation>
    </message>
    <message>
        <source>Holding dp at 0 deg (bar)</source>
        <translation>0 度時的保持 dp（bar）</translation>
    </message>
    <message>
        <source>Stiffness at 0 deg (bar/deg)</source>
        <translation>0 度時的剛性（bar/度）</translation>
    </message>
    <message>
        <source>Friction (bar of dp)</source>
        <translation>摩擦（dp 的 bar）</translation>
    </message>
    <message>
        <source>Nothing stored: %1</source>
        <translation>未儲存：%1</translation>
    </message>
    <message>
        <source>Nothing stored: no identification has run.</source>
        <translation>未儲存：尚未執行辨識。</translation>
    </message>
    <message>
        <source>Storing the model needs the engineer role.</source>
        <translation>儲存模型需要工程師角色。</translation>
    </message>
    <message>
        <source>Not stored: the audit log could not be written: %1</source>
        <translation>未儲存：無法寫入稽核日誌：%1</translation>
    </message>
    <message>
        <source>Not stored: %1</source>
        <translation>未儲存：%1</translation>
    </message>
    <message>
        <source>Model stored in %1.</source>
        <translation>模型已儲存於 %1。</translation>
    </message>
    <message>
        <source>Identify the machine</source>
        <translation>辨識機器</translation>
    </message>
    <message>
        <source>Before the identification</source>
        <translation>辨識之前</translation>
    </message>
    <message>
        <source>The identification moves the joint between holding angles with a small pressure excitation and a slow sweep, for about a minute of machine time, under the safety supervisor (machine range +/- %1 deg, pressures, speed). No patient may be attached: the excitation is not a therapy motion. The result is stored for this machine (%2) only when every fit meets its quality.</source>
        <translation>辨識會在安全監控下（機器範圍 ± %1 度、壓力、速度），以小幅壓力激勵與緩慢掃描使關節在各保持角度之間移動，約需一分鐘機器時間。不可連接病患：激勵並非治療動作。只有在每項擬合皆達品質要求時，才會為此機器（%2）儲存結果。</translation>
    </message>
    <message>
        <source>&amp;Holding angles (deg):</source>
        <translation>保持角度（度）(&amp;H)：</translation>
    </message>
    <message>
        <source>&amp;No patient is attached to the machine</source>
        <translation>機器上沒有連接病患(&amp;N)</translation>
    </message>
    <message>
        <source>Identification running</source>
        <translation>辨識進行中</translation>
    </message>
    <message>
        <source>Cancel stops the session and ramps the joint down to the safe state; nothing is stored.</source>
        <translation>取消會停止療程並使關節降至安全狀態；不會儲存任何內容。</translation>
    </message>
    <message>
        <source>&amp;Cancel run</source>
        <translation>取消執行(&amp;C)</translation>
    </message>
    <message>
        <source>Identification progress</source>
        <translation>辨識進度</translation>
    </message>
    <message>
        <source>Fit results</source>
        <translation>擬合結果</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>量</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>數值</translation>
    </message>
    <message>
        <source>Uncertainty (1 s.e.)</source>
        <translation>不確定度（1 個標準誤）</translation>
    </message>
    <message>
        <source>VAF on held-out data (%)</source>
        <translation>保留資料上的 VAF（%）</translation>
    </message>
    <message>
        <source>Required VAF (%)</source>
        <translation>要求的 VAF（%）</translation>
    </message>
    <message>
        <source>Every fit meets its quality. Finish stores the model in the device file of this machine (audited).</source>
        <translation>每項擬合皆達品質要求。「完成」會將模型儲存於此機器的裝置檔（受稽核）。</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>已拒絕：%1</translation>
    </message>
    <message>
        <source>&amp;Store model</source>
        <translation>儲存模型(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>關閉(&amp;C)</translation>
    </message>
    <message>
        <source>Valve: pressure of muscle a</source>
        <translation>閥：肌肉 a 的壓力</translation>
    </message>
    <message>
        <source>bar</source>
        <translation>bar</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>時間（秒）</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>量測</translation>
    </message>
    <message>
        <source>model</source>
        <translation>模型</translation>
    </message>
    <message>
        <source>held out</source>
        <translation>保留段</translation>
    </message>
    <message>
        <source>Joint: acceleration while sliding</source>
        <translation>關節：滑動時的加速度</translation>
    </message>
    <message>
        <source>deg/s^2</source>
        <translation>度/秒²</translation>
    </message>
</context>
<context>
    <name>softcpm::LivePlot</name>
    <message>
        <source>Time (s)</source>
        <translation>時間 (s)</translation>
    </message>
    <message>
        <source>t = %1 s</source>
        <translation>t = %1 s</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>softcpm::LoginDialog</name>
    <message>
        <source>SoftCPM — create the first administrator</source>
        <translation>SoftCPM — 建立第一位管理員</translation>
    </message>
    <message>
        <source>SoftCPM — log in</source>
        <translation>SoftCPM — 登入</translation>
    </message>
    <message>
        <source>This database has no users yet. Create the first administrator; they can then add therapists and engineers.</source>
        <translation>此資料庫尚無使用者。請建立第一位管理員，之後即可由其新增治療師與工程師。</translation>
    </message>
    <message>
        <source>Log in with your user name and password.</source>
        <translation>請以您的使用者名稱與密碼登入。</translation>
    </message>
    <message>
        <source>&amp;User name:</source>
        <translation>使用者名稱(&amp;U)：</translation>
    </message>
    <message>
        <source>&amp;Full name:</source>
        <translation>全名(&amp;F)：</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>密碼(&amp;P)：</translation>
    </message>
    <message>
        <source>&amp;Repeat password:</source>
        <translation>再次輸入密碼(&amp;R)：</translation>
    </message>
    <message>
        <source>User name</source>
        <translation>使用者名稱</translation>
    </message>
    <message>
        <source>Full name</source>
        <translation>全名</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>密碼</translation>
    </message>
    <message>
        <source>Repeat password</source>
        <translation>再次輸入密碼</translation>
    </message>
    <message>
        <source>at least 8 characters</source>
        <translation>至少 8 個字元</translation>
    </message>
    <message>
        <source>&amp;Create administrator</source>
        <translation>建立管理員(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Log in</source>
        <translation>登入(&amp;L)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>User name: enter your user name.</source>
        <translation>使用者名稱：請輸入您的使用者名稱。</translation>
    </message>
    <message>
        <source>Full name: enter 1 to 200 characters.</source>
        <translation>全名：請輸入 1 到 200 個字元。</translation>
    </message>
    <message>
        <source>Password: at least 8 characters.</source>
        <translation>密碼：至少 8 個字元。</translation>
    </message>
    <message>
        <source>Repeat password: the two passwords differ.</source>
        <translation>再次輸入密碼：兩次輸入的密碼不一致。</translation>
    </message>
    <message>
        <source>Wrong user name or password.</source>
        <translation>使用者名稱或密碼錯誤。</translation>
    </message>
    <message>
        <source>Wait %1 s</source>
        <translation>請等候 %1 秒</translation>
    </message>
</context>
<context>
    <name>softcpm::MainWindow</name>
    <message>
        <source>Simulation mode</source>
        <translation>模擬模式</translation>
    </message>
    <message>
        <source>The joint is simulated; no machine and no patient are connected.</source>
        <translation>關節為模擬；未連接機器與病患。</translation>
    </message>
    <message>
        <source>Session state</source>
        <translation>療程狀態</translation>
    </message>
    <message>
        <source>Idle</source>
        <translation>閒置</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>進行中</translation>
    </message>
    <message>
        <source>SoftCPM — SIMULATION</source>
        <translation>SoftCPM — 模擬</translation>
    </message>
    <message>
        <source>SoftCPM — %1</source>
        <translation>SoftCPM — %1</translation>
    </message>
    <message>
        <source>Checks</source>
        <translation>檢查中</translation>
    </message>
    <message>
        <source>Approach</source>
        <translation>趨近中</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>已暫停</translation>
    </message>
    <message>
        <source>Finishing</source>
        <translation>結束中</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>已完成</translation>
    </message>
    <message>
        <source>SAFE STOP</source>
        <translation>安全停止</translation>
    </message>
    <message>
        <source>Preparing the device…</source>
        <translation>正在準備裝置…</translation>
    </message>
    <message>
        <source>Session started.</source>
        <translation>療程已開始。</translation>
    </message>
    <message>
        <source>Session started. Note: %1</source>
        <translation>療程已開始。注意：%1</translation>
    </message>
    <message>
        <source>The session could not start: %1</source>
        <translation>療程無法開始：%1</translation>
    </message>
    <message>
        <source>Recording failed</source>
        <translation>記錄失敗</translation>
    </message>
    <message>
        <source>Recording failed: %1. The session was put in its safe state.</source>
        <translation>記錄失敗：%1。療程已進入安全狀態。</translation>
    </message>
    <message>
        <source>Session completed.</source>
        <translation>療程已完成。</translation>
    </message>
    <message>
        <source>Session stopped before the end of its profile.</source>
        <translation>療程在運動曲線結束前已停止。</translation>
    </message>
    <message>
        <source>Session aborted after a safe stop.</source>
        <translation>療程因安全停止而中止。</translation>
    </message>
    <message>
        <source>&amp;Session</source>
        <translation>療程(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Engineering</source>
        <translation>工程(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Patients</source>
        <translation>病患(&amp;P)</translation>
    </message>
    <message>
        <source>SIMULATION — no machine and no patient are connected</source>
        <translation>模擬 — 未連接機器與病患</translation>
    </message>
    <message>
        <source>EMERGENCY STOP  (Esc)</source>
        <translation>緊急停止  (Esc)</translation>
    </message>
    <message>
        <source>Emergency stop</source>
        <translation>緊急停止</translation>
    </message>
    <message>
        <source>Stops the machine at once and holds the joint where it is. Shortcuts: Escape, or Ctrl+Space from any dialog.</source>
        <translation>立即停止機器並將關節保持在目前位置。快速鍵：Escape，或在任何對話框中按 Ctrl+Space。</translation>
    </message>
    <message>
        <source>Stop at once, holding the joint (Esc; Ctrl+Space also in dialogs)</source>
        <translation>立即停止並保持關節（Esc；對話框中亦可按 Ctrl+Space）</translation>
    </message>
    <message>
        <source>Stop (F8)</source>
        <translation>停止 (F8)</translation>
    </message>
    <message>
        <source>Stop session</source>
        <translation>停止療程</translation>
    </message>
    <message>
        <source>Finish the session in order: back to rest, pressures down (F8)</source>
        <translation>依序結束療程：回到休息位置、降低壓力 (F8)</translation>
    </message>
    <message>
        <source>&amp;Acknowledge</source>
        <translation>確認(&amp;A)</translation>
    </message>
    <message>
        <source>Acknowledge safe stop</source>
        <translation>確認安全停止</translation>
    </message>
    <message>
        <source>Confirm the safe stop and return to Idle</source>
        <translation>確認安全停止並回到閒置</translation>
    </message>
    <message>
        <source>Pause or resume</source>
        <translation>暫停或繼續</translation>
    </message>
    <message>
        <source>Hold the motion where it is, or continue it (F6)</source>
        <translation>在目前位置暫停動作，或繼續動作 (F6)</translation>
    </message>
    <message>
        <source>Language, records, device and security settings</source>
        <translation>語言、紀錄、裝置與安全性設定</translation>
    </message>
    <message>
        <source>&amp;Calibrate…</source>
        <translation>校正(&amp;C)…</translation>
    </message>
    <message>
        <source>Two-point calibration of the angle and pressure channels</source>
        <translation>角度與壓力通道的兩點校正</translation>
    </message>
    <message>
        <source>Log &amp;off</source>
        <translation>登出(&amp;O)</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>設定</translation>
    </message>
    <message>
        <source>Calibrate</source>
        <translation>校正</translation>
    </message>
    <message>
        <source>Log off</source>
        <translation>登出</translation>
    </message>
    <message>
        <source>Log off (Ctrl+L)</source>
        <translation>登出 (Ctrl+L)</translation>
    </message>
    <message>
        <source>Nobody is logged in. Log in to set up and run sessions.</source>
        <translation>目前無人登入。請登入以設定並執行療程。</translation>
    </message>
    <message>
        <source>&amp;Log in…</source>
        <translation>登入(&amp;L)…</translation>
    </message>
    <message>
        <source>Log in</source>
        <translation>登入</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>時間 (s)</translation>
    </message>
    <message>
        <source>Event</source>
        <translation>事件</translation>
    </message>
    <message>
        <source>Detail</source>
        <translation>詳細資訊</translation>
    </message>
    <message>
        <source>Safety events of this session</source>
        <translation>本療程的安全事件</translation>
    </message>
    <message>
        <source>Pages</source>
        <translation>頁面</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>裝置</translation>
    </message>
    <message>
        <source>Connection health</source>
        <translation>連線狀況</translation>
    </message>
    <message>
        <source>Loop rate</source>
        <translation>迴圈頻率</translation>
    </message>
    <message>
        <source>Latency p99</source>
        <translation>延遲 p99</translation>
    </message>
    <message>
        <source>Overruns</source>
        <translation>超時次數</translation>
    </message>
    <message>
        <source>Logged-in user</source>
        <translation>已登入使用者</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>訊息</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>Not logged in</source>
        <translation>未登入</translation>
    </message>
    <message>
        <source>The emergency stop could not be queued: the engine is not running.</source>
        <translation>無法排入緊急停止：引擎未執行。</translation>
    </message>
    <message>
        <source>EMERGENCY STOP: the joint is held where it is. Acknowledge to continue.</source>
        <translation>緊急停止：關節保持在目前位置。請確認以繼續。</translation>
    </message>
    <message>
        <source>Safe stop acknowledged.</source>
        <translation>已確認安全停止。</translation>
    </message>
    <message>
        <source>Calibration needs the machine: stop the session first.</source>
        <translation>校正需要使用機器：請先停止療程。</translation>
    </message>
    <message>
        <source>No records database is open: nobody can log in.</source>
        <translation>未開啟紀錄資料庫：無法登入。</translation>
    </message>
    <message>
        <source>A session is running: stop it before logging off.</source>
        <translation>療程進行中：請先停止療程再登出。</translation>
    </message>
    <message>
        <source>Logged off.</source>
        <translation>已登出。</translation>
    </message>
    <message>
        <source>Preparing…</source>
        <translation>準備中…</translation>
    </message>
    <message>
        <source>State: %1</source>
        <translation>狀態：%1</translation>
    </message>
    <message>
        <source>Device: %1</source>
        <translation>裝置：%1</translation>
    </message>
    <message>
        <source>Connection: —</source>
        <translation>連線：—</translation>
    </message>
    <message>
        <source>Loop: —</source>
        <translation>迴圈：—</translation>
    </message>
    <message>
        <source>Latency p99: —</source>
        <translation>延遲 p99：—</translation>
    </message>
    <message>
        <source>Overruns: —</source>
        <translation>超時：—</translation>
    </message>
    <message>
        <source>Connection: OK</source>
        <translation>連線：正常</translation>
    </message>
    <message>
        <source>Connection: %1 read errors, %2 write errors</source>
        <translation>連線：%1 次讀取錯誤，%2 次寫入錯誤</translation>
    </message>
    <message>
        <source>Loop: %1 ticks/s</source>
        <translation>迴圈：%1 次/s</translation>
    </message>
    <message>
        <source>Latency p99: %1 µs</source>
        <translation>延遲 p99：%1 µs</translation>
    </message>
    <message>
        <source>Overruns: %1</source>
        <translation>超時：%1</translation>
    </message>
    <message>
        <source>Fault</source>
        <translation>故障</translation>
    </message>
    <message>
        <source> (value %1, limit %2)</source>
        <translation>（數值 %1，限值 %2）</translation>
    </message>
    <message>
        <source>Acknowledged</source>
        <translation>已確認</translation>
    </message>
    <message>
        <source>Resumed</source>
        <translation>已繼續</translation>
    </message>
    <message>
        <source>Patient stop</source>
        <translation>病患停止</translation>
    </message>
    <message>
        <source>the patient pressed the stop button</source>
        <translation>病患按下停止按鈕</translation>
    </message>
    <message>
        <source>Reverse on load</source>
        <translation>遇阻反轉</translation>
    </message>
    <message>
        <source>resisting torque %1 N·m</source>
        <translation>阻力扭矩 %1 N·m</translation>
    </message>
    <message>
        <source>Comfort zone</source>
        <translation>舒適區</translation>
    </message>
    <message>
        <source>range narrowed for the next cycles</source>
        <translation>後續週期的範圍已縮小</translation>
    </message>
    <message>
        <source>Parameter changed</source>
        <translation>參數已變更</translation>
    </message>
    <message>
        <source>session settings</source>
        <translation>療程設定</translation>
    </message>
    <message>
        <source>%1 = %2</source>
        <translation>%1 = %2</translation>
    </message>
    <message>
        <source>Session running</source>
        <translation>療程進行中</translation>
    </message>
    <message>
        <source>A session is running. Quitting stops it at once and holds the joint where it is. Quit anyway?</source>
        <translation>療程進行中。結束程式會立即停止療程並將關節保持在目前位置。仍要結束嗎？</translation>
    </message>
    <message>
        <source>&amp;Training</source>
        <translation>訓練(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;History</source>
        <translation>歷史紀錄(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;Users</source>
        <translation>使用者(&amp;U)</translation>
    </message>
    <message>
        <source>Au&amp;dit</source>
        <translation>稽核(&amp;D)</translation>
    </message>
    <message>
        <source>Setti&amp;ngs…</source>
        <translation>設定(&amp;N)…</translation>
    </message>
    <message>
        <source>Safety e&amp;vents of this session</source>
        <translation>本療程的安全事件(&amp;V)</translation>
    </message>
    <message>
        <source>Resume (F6)</source>
        <translation>繼續 (F6)</translation>
    </message>
    <message>
        <source>Pause (F6)</source>
        <translation>暫停 (F6)</translation>
    </message>
    <message>
        <source>SAFE STOP: %1. The joint is held where it is; find the cause, then acknowledge.</source>
        <translation>安全停止：%1。關節保持在目前位置；請找出原因後再確認。</translation>
    </message>
    <message>
        <source>Latency p99: — (virtual time)</source>
        <translation>延遲 p99：—（虛擬時間）</translation>
    </message>
    <message>
        <source>Loop: virtual time</source>
        <translation>迴圈：虛擬時間</translation>
    </message>
    <message>
        <source>Paused: patient resisting</source>
        <translation>已暫停：病患抵抗</translation>
    </message>
    <message>
        <source>reversal %1 of at most %2 in a short time</source>
        <translation>短時間內第 %1 次反轉（上限 %2 次）</translation>
    </message>
    <message>
        <source>PAUSED: the patient keeps resisting the motion (reverse-on-load %1 times in a short time). Check on the patient, then resume, change the range, or stop.</source>
        <translation>已暫停：病患持續抵抗運動（短時間內負載反轉 %1 次）。請查看病患，然後繼續、變更範圍或停止。</translation>
    </message>
    <message>
        <source>Time limit</source>
        <translation>時間上限</translation>
    </message>
    <message>
        <source>the session ran out of its time limit</source>
        <translation>療程超過其時間上限</translation>
    </message>
    <message>
        <source>STOPPED: the session did not end within its time limit.</source>
        <translation>已停止：療程未在時間上限內結束。</translation>
    </message>
    <message>
        <source>&amp;Commissioning</source>
        <translation>試運轉(&amp;C)</translation>
    </message>
</context>
<context>
    <name>softcpm::MarginWarning</name>
    <message>
        <source>No identified model: the margins of these gains are not known.</source>
        <translation>沒有已辨識的模型：這些增益的穩定裕度未知。</translation>
    </message>
    <message>
        <source>The margins of this controller cannot be predicted.</source>
        <translation>無法預測此控制器的穩定裕度。</translation>
    </message>
    <message>
        <source>Predicted phase margin %1 deg, gain margin %2 dB at %3 Hz.</source>
        <translation>預測相位裕度 %1 度，增益裕度 %2 dB，於 %3 Hz。</translation>
    </message>
    <message>
        <source>Low phase margin</source>
        <translation>相位裕度偏低</translation>
    </message>
    <message>
        <source>With these %1 gains the identified machine&apos;s loop model predicts a phase margin of %2 deg, below %3 deg: the joint may ring or oscillate.

%4

Apply them anyway? Your confirmation is recorded in the audit log.</source>
        <translation>使用這些 %1 增益時，已辨識機器的迴路模型預測相位裕度為 %2 度，低於 %3 度：關節可能振鈴或振盪。

%4

仍要套用嗎？您的確認將記錄於稽核日誌。</translation>
    </message>
    <message>
        <source>Apply anyway</source>
        <translation>仍要套用</translation>
    </message>
    <message>
        <source>Not applied: the predicted phase margin is %1 deg, below %2 deg.</source>
        <translation>未套用：預測相位裕度為 %1 度，低於 %2 度。</translation>
    </message>
    <message>
        <source>Not applied: the confirmation could not be written to the audit log: %1</source>
        <translation>未套用：確認無法寫入稽核日誌：%1</translation>
    </message>
    <message>
        <source>Applied against the warning (recorded): %1</source>
        <translation>不顧警告而套用（已記錄）：%1</translation>
    </message>
</context>
<context>
    <name>softcpm::MotionPreview</name>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>%1 h %2 min</source>
        <translation>%1 h %2 min</translation>
    </message>
    <message>
        <source>%1 min %2 s</source>
        <translation>%1 min %2 s</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>Planned motion</source>
        <translation>預定動作</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>時間 (s)</translation>
    </message>
    <message>
        <source>Angle (deg)</source>
        <translation>角度 (deg)</translation>
    </message>
    <message>
        <source>Planned angle</source>
        <translation>預定角度</translation>
    </message>
    <message>
        <source>Preview of the planned motion</source>
        <translation>預定動作預覽</translation>
    </message>
    <message>
        <source>Planned session time</source>
        <translation>預定療程時間</translation>
    </message>
    <message>
        <source>prescribed lower %1</source>
        <translation>處方下限 %1</translation>
    </message>
    <message>
        <source>prescribed upper %1</source>
        <translation>處方上限 %1</translation>
    </message>
    <message>
        <source>No preview: the settings are not complete.</source>
        <translation>無法預覽：設定尚未完成。</translation>
    </message>
    <message>
        <source>No preview: %1</source>
        <translation>無法預覽：%1</translation>
    </message>
    <message numerus="yes">
        <source>%n cycle(s), %1 of motion; about %2 in all with the checks, the approach and the return to rest.</source>
        <translation>
            <numerusform>%n 個週期，動作時間 %1；含檢查、趨近與回到休息位置，共約 %2。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The plot shows the first %n cycle(s).</source>
        <translation>
            <numerusform>圖表顯示前 %n 個週期。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>softcpm::PatientsPage</name>
    <message>
        <source>&amp;Search:</source>
        <translation>搜尋(&amp;S)：</translation>
    </message>
    <message>
        <source>Record number or name</source>
        <translation>病歷號碼或姓名</translation>
    </message>
    <message>
        <source>Search patients</source>
        <translation>搜尋病患</translation>
    </message>
    <message>
        <source>Record no.</source>
        <translation>病歷號碼</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>姓名</translation>
    </message>
    <message>
        <source>Born</source>
        <translation>出生日期</translation>
    </message>
    <message>
        <source>Joint / side</source>
        <translation>關節 / 側別</translation>
    </message>
    <message>
        <source>Patients</source>
        <translation>病患</translation>
    </message>
    <message>
        <source>&amp;New patient</source>
        <translation>新增病患(&amp;N)</translation>
    </message>
    <message>
        <source>New patient</source>
        <translation>新增病患</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>病患</translation>
    </message>
    <message>
        <source>&amp;Record number:</source>
        <translation>病歷號碼(&amp;R)：</translation>
    </message>
    <message>
        <source>Record number</source>
        <translation>病歷號碼</translation>
    </message>
    <message>
        <source>Unique, 1 to 64 characters</source>
        <translation>唯一，1 至 64 個字元</translation>
    </message>
    <message>
        <source>Na&amp;me:</source>
        <translation>姓名(&amp;M)：</translation>
    </message>
    <message>
        <source>&amp;Date of birth:</source>
        <translation>出生日期(&amp;D)：</translation>
    </message>
    <message>
        <source>Date of birth</source>
        <translation>出生日期</translation>
    </message>
    <message>
        <source>&amp;Joint:</source>
        <translation>關節(&amp;J)：</translation>
    </message>
    <message>
        <source>Treated joint</source>
        <translation>治療關節</translation>
    </message>
    <message>
        <source>S&amp;ide:</source>
        <translation>側別(&amp;I)：</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>側別</translation>
    </message>
    <message>
        <source>N&amp;otes:</source>
        <translation>備註(&amp;O)：</translation>
    </message>
    <message>
        <source>Patient notes</source>
        <translation>病患備註</translation>
    </message>
    <message>
        <source>Patient form problem</source>
        <translation>病患表單問題</translation>
    </message>
    <message>
        <source>&amp;Add patient</source>
        <translation>新增病患(&amp;A)</translation>
    </message>
    <message>
        <source>S&amp;ave changes</source>
        <translation>儲存變更(&amp;A)</translation>
    </message>
    <message>
        <source>Prescriptions (newest first)</source>
        <translation>處方（最新在前）</translation>
    </message>
    <message>
        <source>Valid from</source>
        <translation>生效日期</translation>
    </message>
    <message>
        <source>Lower (°)</source>
        <translation>下限（°）</translation>
    </message>
    <message>
        <source>Upper (°)</source>
        <translation>上限（°）</translation>
    </message>
    <message>
        <source>Max speed (°/s)</source>
        <translation>最大速度（°/s）</translation>
    </message>
    <message>
        <source>Minutes</source>
        <translation>分鐘</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>備註</translation>
    </message>
    <message>
        <source>Prescriptions</source>
        <translation>處方</translation>
    </message>
    <message>
        <source>&amp;Lower angle:</source>
        <translation>下限角度(&amp;L)：</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>Prescribed lower angle</source>
        <translation>處方下限角度</translation>
    </message>
    <message>
        <source>-40 to 40 °</source>
        <translation>-40 至 40 °</translation>
    </message>
    <message>
        <source>&amp;Upper angle:</source>
        <translation>上限角度(&amp;U)：</translation>
    </message>
    <message>
        <source>Prescribed upper angle</source>
        <translation>處方上限角度</translation>
    </message>
    <message>
        <source>-40 to 40 °, at least 5 ° above the lower angle</source>
        <translation>-40 至 40 °，且至少比下限角度高 5 °</translation>
    </message>
    <message>
        <source>Max s&amp;peed:</source>
        <translation>最大速度(&amp;P)：</translation>
    </message>
    <message>
        <source> °/s</source>
        <translation> °/s</translation>
    </message>
    <message>
        <source>Prescribed maximum speed</source>
        <translation>處方最大速度</translation>
    </message>
    <message>
        <source>0.5 to 60 °/s</source>
        <translation>0.5 至 60 °/s</translation>
    </message>
    <message>
        <source>Session &amp;time:</source>
        <translation>療程時間(&amp;T)：</translation>
    </message>
    <message>
        <source> min</source>
        <translation> 分鐘</translation>
    </message>
    <message>
        <source>Prescribed session time</source>
        <translation>處方療程時間</translation>
    </message>
    <message>
        <source>1 to 600 minutes per session</source>
        <translation>每次療程 1 至 600 分鐘</translation>
    </message>
    <message>
        <source>&amp;Valid from:</source>
        <translation>生效日期(&amp;V)：</translation>
    </message>
    <message>
        <source>Prescription valid from</source>
        <translation>處方生效日期</translation>
    </message>
    <message>
        <source>Prescription notes</source>
        <translation>處方備註</translation>
    </message>
    <message>
        <source>Prescription form problem</source>
        <translation>處方表單問題</translation>
    </message>
    <message>
        <source>New &amp;prescription</source>
        <translation>新增處方(&amp;P)</translation>
    </message>
    <message>
        <source>New prescription</source>
        <translation>新增處方</translation>
    </message>
    <message>
        <source>Knee</source>
        <translation>膝關節</translation>
    </message>
    <message>
        <source>Elbow</source>
        <translation>肘關節</translation>
    </message>
    <message>
        <source>Ankle</source>
        <translation>踝關節</translation>
    </message>
    <message>
        <source>Wrist</source>
        <translation>腕關節</translation>
    </message>
    <message>
        <source>Shoulder</source>
        <translation>肩關節</translation>
    </message>
    <message>
        <source>Hip</source>
        <translation>髖關節</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>左側</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>右側</translation>
    </message>
    <message>
        <source>%1, %2</source>
        <translation>%1，%2</translation>
    </message>
    <message>
        <source>No records database is open.</source>
        <translation>尚未開啟病歷資料庫。</translation>
    </message>
    <message>
        <source>Log in to change patient records.</source>
        <translation>請登入以變更病患資料。</translation>
    </message>
    <message>
        <source>Choose or save a patient first.</source>
        <translation>請先選擇或儲存病患。</translation>
    </message>
    <message>
        <source>Not&amp;es:</source>
        <translation>備註(&amp;E)：</translation>
    </message>
    <message>
        <source>Therapy plan</source>
        <translation>治療計畫</translation>
    </message>
    <message>
        <source>T&amp;herapy plan…</source>
        <translation>治療計畫(&amp;H)…</translation>
    </message>
    <message>
        <source>Therapy plan of the chosen prescription</source>
        <translation>所選處方的治療計畫</translation>
    </message>
    <message>
        <source>How range and speed progress from session to session towards a goal, inside the chosen prescription (the newest when none is chosen).</source>
        <translation>範圍與速度如何在所選處方內逐次療程朝目標推進（未選擇時為最新處方）。</translation>
    </message>
    <message>
        <source>%1 to %2 ° → %3 to %4 °, %5 → %6 °/s</source>
        <translation>%1 至 %2 ° → %3 至 %4 °，%5 → %6 °/s</translation>
    </message>
</context>
<context>
    <name>softcpm::PlotPanel</name>
    <message>
        <source>&amp;Window:</source>
        <translation>時間範圍(&amp;W)：</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>Plot time window</source>
        <translation>圖表時間範圍</translation>
    </message>
    <message>
        <source>How many seconds the plots show</source>
        <translation>圖表顯示的秒數</translation>
    </message>
    <message>
        <source>Freeze (F9)</source>
        <translation>凍結 (F9)</translation>
    </message>
    <message>
        <source>Freeze plots</source>
        <translation>凍結圖表</translation>
    </message>
    <message>
        <source>Stop scrolling to inspect the plots while the session goes on (F9). Frozen: drag to zoom, Shift+drag to pan, right click to return.</source>
        <translation>停止捲動，以便在療程進行中檢視圖表 (F9)。凍結時：拖曳可縮放，Shift+拖曳可平移，按右鍵可返回。</translation>
    </message>
    <message>
        <source>&amp;Autoscale</source>
        <translation>自動縮放(&amp;A)</translation>
    </message>
    <message>
        <source>Autoscale the value axes</source>
        <translation>自動縮放數值軸</translation>
    </message>
    <message>
        <source>Fit each value axis to the data shown</source>
        <translation>依顯示的資料調整各數值軸</translation>
    </message>
    <message>
        <source>&amp;Engineer curves</source>
        <translation>工程師曲線(&amp;E)</translation>
    </message>
    <message>
        <source>Show engineer curves</source>
        <translation>顯示工程師曲線</translation>
    </message>
    <message>
        <source>Show the sliding variable with its boundary layer, f̂ and the fuzzy activations</source>
        <translation>顯示滑動變數及其邊界層、f̂ 與模糊激發度</translation>
    </message>
    <message>
        <source>Frozen: drag to zoom, Shift+drag to pan, right click to return</source>
        <translation>已凍結：拖曳可縮放，Shift+拖曳可平移，按右鍵可返回</translation>
    </message>
    <message>
        <source>Joint angle</source>
        <translation>關節角度</translation>
    </message>
    <message>
        <source>Angle (°)</source>
        <translation>角度 (°)</translation>
    </message>
    <message>
        <source>Joint angle plot</source>
        <translation>關節角度圖</translation>
    </message>
    <message>
        <source>Reference</source>
        <translation>參考值</translation>
    </message>
    <message>
        <source>Measured</source>
        <translation>量測值</translation>
    </message>
    <message>
        <source>Tracking error (measured − reference)</source>
        <translation>追蹤誤差（量測值 − 參考值）</translation>
    </message>
    <message>
        <source>Error (°)</source>
        <translation>誤差 (°)</translation>
    </message>
    <message>
        <source>Tracking error plot</source>
        <translation>追蹤誤差圖</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>誤差</translation>
    </message>
    <message>
        <source>Muscle pressures</source>
        <translation>肌肉壓力</translation>
    </message>
    <message>
        <source>Pressure (bar)</source>
        <translation>壓力 (bar)</translation>
    </message>
    <message>
        <source>Muscle pressure plot</source>
        <translation>肌肉壓力圖</translation>
    </message>
    <message>
        <source>A commanded</source>
        <translation>A 指令值</translation>
    </message>
    <message>
        <source>A measured</source>
        <translation>A 量測值</translation>
    </message>
    <message>
        <source>B commanded</source>
        <translation>B 指令值</translation>
    </message>
    <message>
        <source>B measured</source>
        <translation>B 量測值</translation>
    </message>
    <message>
        <source>Control signal Δp</source>
        <translation>控制訊號 Δp</translation>
    </message>
    <message>
        <source>Δp (bar)</source>
        <translation>Δp (bar)</translation>
    </message>
    <message>
        <source>Control signal plot</source>
        <translation>控制訊號圖</translation>
    </message>
    <message>
        <source>Δp</source>
        <translation>Δp</translation>
    </message>
    <message>
        <source>Sliding variable s and boundary layer ±φ</source>
        <translation>滑動變數 s 與邊界層 ±φ</translation>
    </message>
    <message>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <source>Sliding variable plot</source>
        <translation>滑動變數圖</translation>
    </message>
    <message>
        <source>+φ</source>
        <translation>+φ</translation>
    </message>
    <message>
        <source>−φ</source>
        <translation>−φ</translation>
    </message>
    <message>
        <source>Estimated dynamics f̂</source>
        <translation>估計動態 f̂</translation>
    </message>
    <message>
        <source>f̂ (°/s²)</source>
        <translation>f̂ (°/s²)</translation>
    </message>
    <message>
        <source>Estimated dynamics plot</source>
        <translation>估計動態圖</translation>
    </message>
    <message>
        <source>f̂</source>
        <translation>f̂</translation>
    </message>
    <message>
        <source>Fuzzy activations ξ (white 0, dark blue 1)</source>
        <translation>模糊激發度 ξ（白 0，深藍 1）</translation>
    </message>
    <message>
        <source>Set</source>
        <translation>集合</translation>
    </message>
    <message>
        <source>Fuzzy activation strip</source>
        <translation>模糊激發度色帶</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>暫停</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>繼續</translation>
    </message>
    <message>
        <source>Patient stop</source>
        <translation>病患停止</translation>
    </message>
    <message>
        <source>Reverse</source>
        <translation>反轉</translation>
    </message>
    <message>
        <source>Fault</source>
        <translation>故障</translation>
    </message>
    <message>
        <source>E-stop</source>
        <translation>緊急停止</translation>
    </message>
    <message>
        <source>Gain</source>
        <translation>增益</translation>
    </message>
    <message>
        <source>Lower %1°</source>
        <translation>下限 %1°</translation>
    </message>
    <message>
        <source>Upper %1°</source>
        <translation>上限 %1°</translation>
    </message>
    <message>
        <source>Prescribed min %1°</source>
        <translation>處方最小 %1°</translation>
    </message>
    <message>
        <source>Prescribed max %1°</source>
        <translation>處方最大 %1°</translation>
    </message>
</context>
<context>
    <name>softcpm::ProgressView</name>
    <message>
        <source>running</source>
        <translation>進行中</translation>
    </message>
    <message>
        <source>completed</source>
        <translation>已完成</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>已停止</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>已中止</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>已中斷</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>療程</translation>
    </message>
    <message>
        <source>Range reached</source>
        <translation>達到範圍</translation>
    </message>
    <message>
        <source>Angle (deg)</source>
        <translation>角度（°）</translation>
    </message>
    <message>
        <source>Tracking error</source>
        <translation>追蹤誤差</translation>
    </message>
    <message>
        <source>RMS error (deg)</source>
        <translation>RMS 誤差（°）</translation>
    </message>
    <message>
        <source>Resistance</source>
        <translation>阻力</translation>
    </message>
    <message>
        <source>Load (Nm)</source>
        <translation>負載（Nm）</translation>
    </message>
    <message>
        <source>Reverse on load (count)</source>
        <translation>遇阻反轉（次數）</translation>
    </message>
    <message>
        <source>Completed vs prescribed time</source>
        <translation>完成時間與處方時間</translation>
    </message>
    <message>
        <source>Time (min)</source>
        <translation>時間（分鐘）</translation>
    </message>
    <message>
        <source>Range reached (min to max)</source>
        <translation>達到範圍（最小至最大）</translation>
    </message>
    <message>
        <source>Prescribed limits</source>
        <translation>處方限制</translation>
    </message>
    <message>
        <source>RMS tracking error</source>
        <translation>RMS 追蹤誤差</translation>
    </message>
    <message>
        <source>Peak load</source>
        <translation>峰值負載</translation>
    </message>
    <message>
        <source>Mean load</source>
        <translation>平均負載</translation>
    </message>
    <message>
        <source>Reverse on load</source>
        <translation>遇阻反轉</translation>
    </message>
    <message>
        <source>Completed</source>
        <translation>已完成</translation>
    </message>
    <message>
        <source>Prescribed</source>
        <translation>處方</translation>
    </message>
    <message>
        <source>Range reached per session</source>
        <translation>每次療程達到的範圍</translation>
    </message>
    <message>
        <source>Tracking error per session</source>
        <translation>每次療程的追蹤誤差</translation>
    </message>
    <message>
        <source>Resistance per session</source>
        <translation>每次療程的阻力</translation>
    </message>
    <message>
        <source>Completed versus prescribed time per session</source>
        <translation>每次療程完成時間與處方時間</translation>
    </message>
    <message>
        <source>No.</source>
        <translation>編號</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>日期</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>狀態</translation>
    </message>
    <message>
        <source>Range (deg)</source>
        <translation>範圍（°）</translation>
    </message>
    <message>
        <source>Peak load (Nm)</source>
        <translation>峰值負載（Nm）</translation>
    </message>
    <message>
        <source>Mean load (Nm)</source>
        <translation>平均負載（Nm）</translation>
    </message>
    <message>
        <source>Completed / prescribed (min)</source>
        <translation>完成 / 處方（分鐘）</translation>
    </message>
    <message>
        <source>Sessions of the patient</source>
        <translation>病患的療程</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <source>Progress: choose a patient on the Patients page</source>
        <translation>進展：請在病患頁面選擇病患</translation>
    </message>
    <message>
        <source>Progress of %1</source>
        <translation>%1 的進展</translation>
    </message>
    <message>
        <source>%1 to %2</source>
        <translation>%1 至 %2</translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <source>Planned range (therapy plan)</source>
        <translation>計畫範圍（治療計畫）</translation>
    </message>
    <message>
        <source>Plan step</source>
        <translation>計畫步驟</translation>
    </message>
    <message>
        <source>Planned</source>
        <translation>計畫</translation>
    </message>
    <message>
        <source>Accepted</source>
        <translation>採用</translation>
    </message>
    <message>
        <source>%1 to %2, %3 deg/s</source>
        <translation>%1 至 %2，%3 °/s</translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation>%1／%2</translation>
    </message>
    <message>
        <source>as planned</source>
        <translation>依計畫</translation>
    </message>
    <message>
        <source>Planned speed</source>
        <translation>計畫速度</translation>
    </message>
    <message>
        <source>Speed run</source>
        <translation>實際執行速度</translation>
    </message>
    <message>
        <source>Speed (deg/s)</source>
        <translation>速度 (°/s)</translation>
    </message>
</context>
<context>
    <name>softcpm::Records</name>
    <message>
        <source>The Qt SQL driver %1 is not installed (Debian: libqt6sql6-sqlite for SQLite, libqt6sql6-psql for PostgreSQL).</source>
        <translation>未安裝 Qt SQL 驅動程式 %1（Debian：SQLite 請安裝 libqt6sql6-sqlite，PostgreSQL 請安裝 libqt6sql6-psql）。</translation>
    </message>
    <message>
        <source>%1 was written by a newer SoftCPM (schema %2); this program knows schema %3. It was not changed.</source>
        <translation>%1 由較新版的 SoftCPM 寫入（結構描述 %2）；本程式僅支援結構描述 %3。未變更該檔案。</translation>
    </message>
    <message>
        <source>%1 is not a SoftCPM records database (it holds other data and no SoftCPM schema_info). It was not changed.</source>
        <translation>%1 不是 SoftCPM 紀錄資料庫（其中含有其他資料，且沒有 SoftCPM schema_info）。未變更該資料庫。</translation>
    </message>
    <message>
        <source>reading the database&apos;s tables</source>
        <translation>讀取資料庫的資料表</translation>
    </message>
    <message>
        <source>Cannot read %1: %2</source>
        <translation>無法讀取 %1：%2</translation>
    </message>
    <message>
        <source>%1 is not a SoftCPM records database (it is not an SQLite file). It was not changed.</source>
        <translation>%1 不是 SoftCPM 紀錄資料庫（不是 SQLite 檔案）。未變更該檔案。</translation>
    </message>
    <message>
        <source>%1 is damaged (integrity check: %2). It was not changed.</source>
        <translation>%1 已損壞（完整性檢查：%2）。未變更該檔案。</translation>
    </message>
    <message>
        <source>%1 is damaged (%2). It was not changed.</source>
        <translation>%1 已損壞（%2）。未變更該檔案。</translation>
    </message>
    <message>
        <source>The database location is empty; give %1.</source>
        <translation>資料庫位置為空；請指定 %1。</translation>
    </message>
    <message>
        <source>The database location &quot;sqlite:&quot; has no file path.</source>
        <translation>資料庫位置 &quot;sqlite:&quot; 沒有檔案路徑。</translation>
    </message>
    <message>
        <source>The database kind &quot;%1&quot; is not supported; give %2.</source>
        <translation>不支援資料庫類型「%1」；請指定 %2。</translation>
    </message>
    <message>
        <source>The PostgreSQL port must be between 1 and 65535 (got %1).</source>
        <translation>PostgreSQL 連接埠必須介於 1 到 65535 之間（目前為 %1）。</translation>
    </message>
    <message>
        <source>This system has no folder for application data.</source>
        <translation>此系統沒有應用程式資料資料夾。</translation>
    </message>
    <message>
        <source>The database location has no file path.</source>
        <translation>資料庫位置沒有檔案路徑。</translation>
    </message>
    <message>
        <source>%1 is not a file. It was not changed.</source>
        <translation>%1 不是檔案，未做變更。</translation>
    </message>
    <message>
        <source>setting up the connection</source>
        <translation>建立連線</translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation>無法開啟 %1：%2</translation>
    </message>
    <message>
        <source>setting up %1</source>
        <translation>設定 %1</translation>
    </message>
    <message>
        <source>Cannot switch %1 to write-ahead logging (journal mode is &quot;%2&quot;).</source>
        <translation>無法將 %1 切換為預寫式日誌（write-ahead logging）模式（日誌模式為 &quot;%2&quot;）。</translation>
    </message>
    <message>
        <source>closing interrupted sessions</source>
        <translation>關閉中斷的療程</translation>
    </message>
    <message>
        <source>checking running sessions</source>
        <translation>檢查執行中的療程</translation>
    </message>
    <message>
        <source>marking session %1 as being recorded</source>
        <translation>將療程 %1 標記為記錄中</translation>
    </message>
    <message>
        <source>Session %1 is being recorded elsewhere.</source>
        <translation>療程 %1 正在其他地方記錄。</translation>
    </message>
    <message>
        <source>Cannot create the lock file %1 of session %2.</source>
        <translation>無法建立療程 %2 的鎖定檔 %1。</translation>
    </message>
    <message>
        <source>%1 must be %2 to %3 characters long (it has %4).</source>
        <translation>%1 長度須為 %2 至 %3 個字元（目前為 %4）。</translation>
    </message>
    <message>
        <source>%1 may have at most %2 characters (it has %3).</source>
        <translation>%1 最多 %2 個字元（目前為 %3）。</translation>
    </message>
    <message>
        <source>%1 must be between %2 and %3 %4 (got %5).</source>
        <translation>%1 須介於 %2 與 %3 %4 之間（目前為 %5）。</translation>
    </message>
    <message>
        <source>Login must be 1 to 64 characters of A-Z, a-z, 0-9, &apos;.&apos;, &apos;_&apos; or &apos;-&apos; (got &quot;%1&quot;).</source>
        <translation>帳號須為 1 至 64 個字元，僅限 A-Z、a-z、0-9、&apos;.&apos;、&apos;_&apos; 或 &apos;-&apos;（目前為 &quot;%1&quot;）。</translation>
    </message>
    <message>
        <source>Password must be 8 to 1024 characters long (it has %1).</source>
        <translation>密碼長度須為 8 至 1024 個字元（目前為 %1）。</translation>
    </message>
    <message>
        <source>Record number</source>
        <translation>病歷號碼</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>姓名</translation>
    </message>
    <message>
        <source>Date of birth must be a valid date between 1900-01-01 and today (got &quot;%1&quot;).</source>
        <translation>出生日期須為 1900-01-01 至今日之間的有效日期（目前為 &quot;%1&quot;）。</translation>
    </message>
    <message>
        <source>invalid</source>
        <translation>無效</translation>
    </message>
    <message>
        <source>Joint must be one of %1 (got &quot;%2&quot;).</source>
        <translation>關節須為 %1 其中之一（目前為 &quot;%2&quot;）。</translation>
    </message>
    <message>
        <source>Side must be left or right (got &quot;%1&quot;).</source>
        <translation>側別須為左側或右側（目前為 &quot;%1&quot;）。</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>備註</translation>
    </message>
    <message>
        <source>Lower limit</source>
        <translation>下限</translation>
    </message>
    <message>
        <source>Upper limit</source>
        <translation>上限</translation>
    </message>
    <message>
        <source>Upper limit must be at least 5 ° above the lower limit (lower %1 °, upper %2 °).</source>
        <translation>上限須比下限至少高 5 °（下限 %1 °，上限 %2 °）。</translation>
    </message>
    <message>
        <source>Maximum speed</source>
        <translation>最大速度</translation>
    </message>
    <message>
        <source>Session time</source>
        <translation>療程時間</translation>
    </message>
    <message>
        <source>minutes</source>
        <translation>分鐘</translation>
    </message>
    <message>
        <source>Valid from must be a valid date.</source>
        <translation>生效日期須為有效日期。</translation>
    </message>
    <message>
        <source>writing the audit log</source>
        <translation>寫入稽核日誌</translation>
    </message>
    <message>
        <source>reading users</source>
        <translation>讀取使用者</translation>
    </message>
    <message>
        <source>%1 needs a signed-in user (&quot;%2&quot; is not a known user).</source>
        <translation>%1 需要已登入的使用者（&quot;%2&quot; 不是已知使用者）。</translation>
    </message>
    <message>
        <source>reading the records</source>
        <translation>讀取紀錄</translation>
    </message>
    <message>
        <source>There is no patient with id %1.</source>
        <translation>沒有 ID 為 %1 的病患。</translation>
    </message>
    <message>
        <source>saving the user</source>
        <translation>儲存使用者</translation>
    </message>
    <message>
        <source>%1 needs an active user; %2 is deactivated.</source>
        <translation>%1 需要啟用中的使用者；%2 已停用。</translation>
    </message>
    <message>
        <source>%1 needs the %2 role (%3 is %4).</source>
        <translation>%1 需要 %2 角色（%3 為 %4）。</translation>
    </message>
    <message>
        <source>Full name</source>
        <translation>全名</translation>
    </message>
    <message>
        <source>creating the administrator</source>
        <translation>建立管理員</translation>
    </message>
    <message>
        <source>The first administrator exists already; further users are created by an administrator.</source>
        <translation>第一位管理員已存在；其他使用者須由管理員建立。</translation>
    </message>
    <message>
        <source>signing in</source>
        <translation>登入</translation>
    </message>
    <message>
        <source>Creating users</source>
        <translation>建立使用者</translation>
    </message>
    <message>
        <source>creating the user</source>
        <translation>建立使用者</translation>
    </message>
    <message>
        <source>Login &quot;%1&quot; is taken already; choose another.</source>
        <translation>帳號 &quot;%1&quot; 已被使用，請另選一個。</translation>
    </message>
    <message>
        <source>Changing user roles</source>
        <translation>變更使用者角色</translation>
    </message>
    <message>
        <source>changing the user&apos;s role</source>
        <translation>變更使用者的角色</translation>
    </message>
    <message>
        <source>There is no user with id %1.</source>
        <translation>沒有 ID 為 %1 的使用者。</translation>
    </message>
    <message>
        <source>%1 is the last active administrator; make another user administrator first.</source>
        <translation>%1 是最後一位啟用中的管理員；請先將另一位使用者設為管理員。</translation>
    </message>
    <message>
        <source>Activating or deactivating users</source>
        <translation>啟用或停用使用者</translation>
    </message>
    <message>
        <source>changing the user&apos;s state</source>
        <translation>變更使用者的狀態</translation>
    </message>
    <message>
        <source>%1 is the last active administrator and cannot be deactivated; make another user administrator first.</source>
        <translation>%1 是最後一位啟用中的管理員，無法停用；請先將另一位使用者設為管理員。</translation>
    </message>
    <message>
        <source>Changing your password</source>
        <translation>變更您的密碼</translation>
    </message>
    <message>
        <source>Changing another user&apos;s password</source>
        <translation>變更其他使用者的密碼</translation>
    </message>
    <message>
        <source>changing the password</source>
        <translation>變更密碼</translation>
    </message>
    <message>
        <source>Adding patients</source>
        <translation>新增病患</translation>
    </message>
    <message>
        <source>adding the patient</source>
        <translation>新增病患</translation>
    </message>
    <message>
        <source>Record number &quot;%1&quot; belongs to another patient already.</source>
        <translation>病歷號碼 &quot;%1&quot; 已屬於另一位病患。</translation>
    </message>
    <message>
        <source>Changing patients</source>
        <translation>修改病患資料</translation>
    </message>
    <message>
        <source>changing the patient</source>
        <translation>修改病患資料</translation>
    </message>
    <message>
        <source>reading patients</source>
        <translation>讀取病患資料</translation>
    </message>
    <message>
        <source>Adding prescriptions</source>
        <translation>新增處方</translation>
    </message>
    <message>
        <source>adding the prescription</source>
        <translation>新增處方</translation>
    </message>
    <message>
        <source>reading prescriptions</source>
        <translation>讀取處方</translation>
    </message>
    <message>
        <source>Saving CPM presets</source>
        <translation>儲存 CPM 預設組</translation>
    </message>
    <message>
        <source>Preset name</source>
        <translation>預設組名稱</translation>
    </message>
    <message>
        <source>Preset settings are empty.</source>
        <translation>預設組設定為空。</translation>
    </message>
    <message>
        <source>saving the preset</source>
        <translation>儲存預設組</translation>
    </message>
    <message>
        <source>Deleting CPM presets</source>
        <translation>刪除 CPM 預設組</translation>
    </message>
    <message>
        <source>deleting the preset</source>
        <translation>刪除預設組</translation>
    </message>
    <message>
        <source>There is no preset with id %1.</source>
        <translation>沒有 ID 為 %1 的預設組。</translation>
    </message>
    <message>
        <source>reading presets</source>
        <translation>讀取預設組</translation>
    </message>
    <message>
        <source>Saving gain sets</source>
        <translation>儲存增益組</translation>
    </message>
    <message>
        <source>Gain set name</source>
        <translation>增益組名稱</translation>
    </message>
    <message>
        <source>Controller must be one of %1 (got &quot;%2&quot;).</source>
        <translation>控制器須為 %1 其中之一（目前為 &quot;%2&quot;）。</translation>
    </message>
    <message>
        <source>The gain set has no parameters.</source>
        <translation>此增益組沒有參數。</translation>
    </message>
    <message>
        <source>saving the gain set</source>
        <translation>儲存增益組</translation>
    </message>
    <message>
        <source>reading gain sets</source>
        <translation>讀取增益組</translation>
    </message>
    <message>
        <source>Changing gains</source>
        <translation>變更增益</translation>
    </message>
    <message>
        <source>Parameter name</source>
        <translation>參數名稱</translation>
    </message>
    <message>
        <source>%1 must be a finite number.</source>
        <translation>%1 須為有限數值。</translation>
    </message>
    <message>
        <source>recording the gain change</source>
        <translation>記錄增益變更</translation>
    </message>
    <message>
        <source>Changing the calibration</source>
        <translation>變更校正</translation>
    </message>
    <message>
        <source>Calibration channel</source>
        <translation>校正通道</translation>
    </message>
    <message>
        <source>recording the calibration</source>
        <translation>記錄校正</translation>
    </message>
    <message>
        <source>Starting sessions</source>
        <translation>開始療程</translation>
    </message>
    <message>
        <source>A session on a real device needs a patient; choose one first.</source>
        <translation>在實體裝置上的療程需要病患；請先選擇病患。</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>裝置</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>控制器</translation>
    </message>
    <message>
        <source>starting the session</source>
        <translation>開始療程</translation>
    </message>
    <message>
        <source>A finished session needs a final status (not running).</source>
        <translation>已結束的療程需要最終狀態（非執行中）。</translation>
    </message>
    <message>
        <source>finishing the session</source>
        <translation>結束療程</translation>
    </message>
    <message>
        <source>There is no session with id %1.</source>
        <translation>沒有 ID 為 %1 的療程。</translation>
    </message>
    <message>
        <source>Note kind</source>
        <translation>備註類型</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>備註</translation>
    </message>
    <message>
        <source>Note time must be a finite number of seconds &gt;= 0 (got %1).</source>
        <translation>備註時間須為 &gt;= 0 的有限秒數（目前為 %1）。</translation>
    </message>
    <message>
        <source>adding the session note</source>
        <translation>新增療程備註</translation>
    </message>
    <message>
        <source>reading sessions</source>
        <translation>讀取療程</translation>
    </message>
    <message>
        <source>Reading the audit log</source>
        <translation>讀取稽核日誌</translation>
    </message>
    <message>
        <source>reading the audit log</source>
        <translation>讀取稽核日誌</translation>
    </message>
    <message>
        <source>creating the records schema</source>
        <translation>建立紀錄資料庫結構</translation>
    </message>
    <message>
        <source>adding CPM presets to the records schema</source>
        <translation>將 CPM 預設組加入紀錄資料庫結構</translation>
    </message>
    <message>
        <source>reading schema_info</source>
        <translation>讀取 schema_info</translation>
    </message>
    <message>
        <source>The records database has no valid schema version (&quot;%1&quot;).</source>
        <translation>紀錄資料庫沒有有效的結構版本（&quot;%1&quot;）。</translation>
    </message>
    <message>
        <source>migrating the records schema</source>
        <translation>遷移紀錄資料庫結構</translation>
    </message>
    <message>
        <source>locking the records schema</source>
        <translation>鎖定紀錄資料庫結構</translation>
    </message>
    <message>
        <source>The records schema went back from version %1 to %2 while it was being migrated.</source>
        <translation>紀錄資料庫結構在遷移期間由版本 %1 退回至 %2。</translation>
    </message>
    <message>
        <source>No migration from schema %1.</source>
        <translation>無法從結構版本 %1 遷移。</translation>
    </message>
    <message>
        <source>recording the schema version</source>
        <translation>記錄結構版本</translation>
    </message>
    <message>
        <source>Error while %1: %2</source>
        <translation>%1時發生錯誤：%2</translation>
    </message>
    <message>
        <source>Error while %1: no id was returned.</source>
        <translation>%1時發生錯誤：未傳回 ID。</translation>
    </message>
    <message>
        <source>The password comes from libpq: the environment variable PGPASSWORD, a password file (~/.pgpass or the file named by PGPASSFILE, mode 0600, lines HOST:PORT:DATABASE:USER:PASSWORD) or a service file (PGSERVICEFILE or ~/.pg_service.conf, chosen with postgresql://?service=NAME).</source>
        <translation>密碼由 libpq 取得：環境變數 PGPASSWORD、密碼檔（~/.pgpass 或 PGPASSFILE 指定的檔案，權限 0600，每行 HOST:PORT:DATABASE:USER:PASSWORD）或服務檔（PGSERVICEFILE 或 ~/.pg_service.conf，以 postgresql://?service=NAME 選擇）。</translation>
    </message>
    <message>
        <source> The password file %1 has mode %2: libpq ignores it until only its owner may read it (chmod 600 %1).</source>
        <translation> 密碼檔 %1 的權限為 %2：在只有擁有者可讀之前 libpq 會忽略它（chmod 600 %1）。</translation>
    </message>
    <message>
        <source>The PostgreSQL location contains a password; SoftCPM refuses it there (a command line is readable by every user of this machine, and settings are kept in a file). Give %1 without the password. %2</source>
        <translation>PostgreSQL 位置含有密碼；SoftCPM 拒絕於此處使用密碼（本機所有使用者都能讀取命令列，設定則存於檔案中）。請提供不含密碼的 %1。%2</translation>
    </message>
    <message>
        <source>%1 is read-only for this user (%2); SoftCPM needs to write to its records database. It was not changed.</source>
        <translation>%1 對此使用者為唯讀（%2）；SoftCPM 需要寫入其紀錄資料庫。檔案未被變更。</translation>
    </message>
    <message>
        <source>The folder %1 is read-only for this user (%2); SoftCPM needs to create the database&apos;s -wal and -shm files there. %3 was not changed.</source>
        <translation>資料夾 %1 對此使用者為唯讀（%2）；SoftCPM 需要在其中建立資料庫的 -wal 與 -shm 檔案。%3 未被變更。</translation>
    </message>
    <message>
        <source>The PostgreSQL location must start with postgresql:// (two slashes); expected %1.</source>
        <translation>PostgreSQL 位置必須以 postgresql://（兩個斜線）開頭；應為 %1。</translation>
    </message>
    <message>
        <source>The PostgreSQL location is not a valid URL; expected %1, with special characters in the user name percent-encoded (%40 for @, %3A for :, %2F for /).</source>
        <translation>PostgreSQL 位置不是有效的 URL；應為 %1，使用者名稱中的特殊字元需以百分比編碼（@ 為 %40、: 為 %3A、/ 為 %2F）。</translation>
    </message>
    <message>
        <source>The PostgreSQL location must not end with &quot;#...&quot;.</source>
        <translation>PostgreSQL 位置不得以「#...」結尾。</translation>
    </message>
    <message>
        <source>The PostgreSQL location takes one option, ?service=NAME (a service of the PostgreSQL service file); nothing else after the database name.</source>
        <translation>PostgreSQL 位置只接受一個選項 ?service=NAME（PostgreSQL 服務檔中的服務）；資料庫名稱之後不可有其他內容。</translation>
    </message>
    <message>
        <source>The PostgreSQL service name may hold letters, digits, &apos;_&apos;, &apos;.&apos; and &apos;-&apos; (1 to 63 characters).</source>
        <translation>PostgreSQL 服務名稱可包含字母、數字、「_」、「.」與「-」（1 至 63 個字元）。</translation>
    </message>
    <message>
        <source>The PostgreSQL location has no host; expected %1.</source>
        <translation>PostgreSQL 位置沒有主機；應為 %1。</translation>
    </message>
    <message>
        <source>The PostgreSQL location has no user name; expected %1.</source>
        <translation>PostgreSQL 位置沒有使用者名稱；應為 %1。</translation>
    </message>
    <message>
        <source>The PostgreSQL location needs one database name after the host (%1).</source>
        <translation>PostgreSQL 位置在主機之後需要一個資料庫名稱（%1）。</translation>
    </message>
    <message>
        <source>Cannot create the folder for the records: %1</source>
        <translation>無法建立紀錄資料夾：%1</translation>
    </message>
    <message>
        <source>%1 does not exist; nothing was created (a new records database is created by &quot;softcpm-cli user add&quot; or on request).</source>
        <translation>%1 不存在；未建立任何內容（新的紀錄資料庫由「softcpm-cli user add」或明確要求時建立）。</translation>
    </message>
    <message>
        <source>Cannot connect to %1: %2%3</source>
        <translation>無法連線至 %1：%2%3</translation>
    </message>
    <message>
        <source>compacting the records file</source>
        <translation>正在壓縮紀錄檔案</translation>
    </message>
    <message>
        <source>Error while reading the samples of session %1: %2</source>
        <translation>讀取療程 %1 的取樣時發生錯誤：%2</translation>
    </message>
    <message>
        <source>session %1, %2-%3 s (samples %4-%5): damaged block: %6</source>
        <translation>療程 %1，%2-%3 秒（取樣 %4-%5）：損壞的區塊：%6</translation>
    </message>
    <message>
        <source>the block holds %1 samples from %2, its row says %3 from %4</source>
        <translation>區塊含有自 %2 起的 %1 筆取樣，其資料列記載自 %4 起的 %3 筆</translation>
    </message>
    <message>
        <source>converting the samples to blocks</source>
        <translation>正在將取樣轉換為區塊</translation>
    </message>
    <message>
        <source>Converting the samples to blocks stored %1 of %2 samples; the database was not changed.</source>
        <translation>轉換為區塊時僅儲存了 %2 筆取樣中的 %1 筆；資料庫未被變更。</translation>
    </message>
    <message>
        <source>adding the sample blocks table</source>
        <translation>正在新增取樣區塊資料表</translation>
    </message>
    <message>
        <source>adding the session archives table</source>
        <translation>新增療程封存表</translation>
    </message>
    <message>
        <source>copying %1</source>
        <translation>複製 %1</translation>
    </message>
    <message>
        <source>reading the sample blocks</source>
        <translation>讀取樣本區塊</translation>
    </message>
    <message>
        <source>%1: there is no such archive file.</source>
        <translation>%1：沒有這個封存檔案。</translation>
    </message>
    <message>
        <source>%1: cannot be opened as an archive: %2</source>
        <translation>%1：無法以封存檔開啟：%2</translation>
    </message>
    <message>
        <source>writing the archive</source>
        <translation>寫入封存檔</translation>
    </message>
    <message>
        <source>There is no session %1.</source>
        <translation>沒有療程 %1。</translation>
    </message>
    <message>
        <source>closing the archive</source>
        <translation>關閉封存檔</translation>
    </message>
    <message>
        <source>reading the session archives</source>
        <translation>讀取療程封存</translation>
    </message>
    <message>
        <source>--before: not a valid date (YYYY-MM-DD).</source>
        <translation>--before：不是有效的日期（YYYY-MM-DD）。</translation>
    </message>
    <message>
        <source>finding sessions to archive</source>
        <translation>尋找要封存的療程</translation>
    </message>
    <message>
        <source>archiving sessions</source>
        <translation>封存療程</translation>
    </message>
    <message>
        <source>Session %1 is still running; it cannot be archived.</source>
        <translation>療程 %1 仍在進行中；無法封存。</translation>
    </message>
    <message>
        <source>Session %1 is already archived (%2).</source>
        <translation>療程 %1 已封存（%2）。</translation>
    </message>
    <message>
        <source>Session %1 has no samples to archive.</source>
        <translation>療程 %1 沒有可封存的樣本。</translation>
    </message>
    <message>
        <source>Writing the archive %1 failed (%2); the samples were left in the database.</source>
        <translation>寫入封存檔 %1 失敗（%2）；樣本仍保留在資料庫中。</translation>
    </message>
    <message>
        <source>%1: cannot be synced: %2</source>
        <translation>%1：無法同步至磁碟：%2</translation>
    </message>
    <message>
        <source>%1: cannot be renamed to %2: %3</source>
        <translation>%1：無法重新命名為 %2：%3</translation>
    </message>
    <message>
        <source>%1: the archive read back differs from the database; the samples were left in the database.</source>
        <translation>%1：讀回的封存檔與資料庫不同；樣本仍保留在資料庫中。</translation>
    </message>
    <message>
        <source>archiving session samples</source>
        <translation>封存療程樣本</translation>
    </message>
    <message>
        <source>Session %1&apos;s samples changed while it was archived; nothing was removed.</source>
        <translation>療程 %1 的樣本在封存期間有所變更；未移除任何資料。</translation>
    </message>
    <message>
        <source>restoring sessions</source>
        <translation>還原療程</translation>
    </message>
    <message>
        <source>%1 is not a SoftCPM session archive.</source>
        <translation>%1 不是 SoftCPM 療程封存檔。</translation>
    </message>
    <message>
        <source>reading the archive</source>
        <translation>讀取封存檔</translation>
    </message>
    <message>
        <source>%1 was written by a newer SoftCPM (schema %2); this program knows %3.</source>
        <translation>%1 由較新版的 SoftCPM 寫入（結構描述 %2）；本程式只認得 %3。</translation>
    </message>
    <message>
        <source>%1 holds session %2 of %3 (started %4 on %5), which is not a session of this database; nothing was restored.</source>
        <translation>%1 包含 %3 的療程 %2（開始於 %4，站台 %5），並非本資料庫的療程；未還原任何資料。</translation>
    </message>
    <message>
        <source>The samples of session %1 are in the database already; nothing was restored.</source>
        <translation>療程 %1 的樣本已在資料庫中；未還原任何資料。</translation>
    </message>
    <message>
        <source>%1 holds %2 samples in %3 blocks of session %4; the database archived %5 in %6. Nothing was restored.</source>
        <translation>%1 包含療程 %4 的 %2 筆樣本（%3 個區塊）；資料庫封存的是 %5 筆（%6 個區塊）。未還原任何資料。</translation>
    </message>
    <message>
        <source>restoring session samples</source>
        <translation>還原療程樣本</translation>
    </message>
    <message>
        <source>The samples of session %1 were archived on %2 to %3; restore them first (softcpm-cli restore, or Restore on the Sessions page).</source>
        <translation>療程 %1 的樣本已於 %2 封存至 %3；請先還原（softcpm-cli restore，或療程頁面上的「還原」）。</translation>
    </message>
    <message>
        <source>reading failed sign-ins</source>
        <translation>讀取登入失敗紀錄</translation>
    </message>
    <message numerus="yes">
        <source>%n failed sign-in(s) in a row for &quot;%1&quot;: the next attempt is taken in %2 s.</source>
        <translation>
            <numerusform>「%1」已連續登入失敗 %n 次：下次嘗試將在 %2 秒後受理。</numerusform>
        </translation>
    </message>
    <message>
        <source>Reading failed sign-ins</source>
        <translation>讀取登入失敗紀錄</translation>
    </message>
    <message>
        <source>Clearing failed sign-ins</source>
        <translation>清除登入失敗紀錄</translation>
    </message>
    <message>
        <source>clearing failed sign-ins</source>
        <translation>清除登入失敗紀錄</translation>
    </message>
    <message>
        <source>&quot;%1&quot; has no failed sign-ins on record.</source>
        <translation>「%1」沒有登入失敗紀錄。</translation>
    </message>
    <message>
        <source>adding the failed sign-ins table</source>
        <translation>新增登入失敗紀錄資料表</translation>
    </message>
    <message>
        <source>Setting therapy plans</source>
        <translation>設定治療計畫</translation>
    </message>
    <message>
        <source>setting the therapy plan</source>
        <translation>設定治療計畫</translation>
    </message>
    <message>
        <source>There is no prescription with id %1.</source>
        <translation>沒有 ID 為 %1 的處方。</translation>
    </message>
    <message>
        <source>reading therapy plans</source>
        <translation>讀取治療計畫</translation>
    </message>
    <message>
        <source>Therapy plan %1 is not a plan of this session&apos;s patient.</source>
        <translation>治療計畫 %1 不屬於此療程的病患。</translation>
    </message>
    <message>
        <source>adding therapy plans</source>
        <translation>新增治療計畫</translation>
    </message>
    <message>
        <source>%1 must be at least %2 %3, %4 (got %5 %3).</source>
        <translation>%1 必須至少為 %2 %3，即%4（收到 %5 %3）。</translation>
    </message>
    <message>
        <source>%1 must be at most %2 %3, %4 (got %5 %3).</source>
        <translation>%1 最多只能為 %2 %3，即%4（收到 %5 %3）。</translation>
    </message>
    <message>
        <source>Start lower angle</source>
        <translation>起始下限角度</translation>
    </message>
    <message>
        <source>Start upper angle</source>
        <translation>起始上限角度</translation>
    </message>
    <message>
        <source>Start speed</source>
        <translation>起始速度</translation>
    </message>
    <message>
        <source>Goal lower angle</source>
        <translation>目標下限角度</translation>
    </message>
    <message>
        <source>Goal upper angle</source>
        <translation>目標上限角度</translation>
    </message>
    <message>
        <source>Goal speed</source>
        <translation>目標速度</translation>
    </message>
    <message>
        <source>Range step</source>
        <translation>範圍步幅</translation>
    </message>
    <message>
        <source>Speed step</source>
        <translation>速度步幅</translation>
    </message>
    <message>
        <source>the prescription&apos;s lower limit</source>
        <translation>處方的下限</translation>
    </message>
    <message>
        <source>the prescription&apos;s upper limit</source>
        <translation>處方的上限</translation>
    </message>
    <message>
        <source>the prescription&apos;s maximum speed</source>
        <translation>處方的最高速度</translation>
    </message>
    <message>
        <source>the goal lower angle</source>
        <translation>目標下限角度</translation>
    </message>
    <message>
        <source>the goal upper angle</source>
        <translation>目標上限角度</translation>
    </message>
    <message>
        <source>the goal speed</source>
        <translation>目標速度</translation>
    </message>
    <message>
        <source>Start upper angle must be at least %1 ° above the start lower angle (lower %2 °, upper %3 °).</source>
        <translation>起始上限角度必須比起始下限角度至少高 %1 °（下限 %2 °，上限 %3 °）。</translation>
    </message>
    <message>
        <source>Range step must be more than 0 ° when the goal range is wider than the start range.</source>
        <translation>目標範圍比起始範圍寬時，範圍步幅必須大於 0 °。</translation>
    </message>
    <message>
        <source>Speed step must be more than 0 °/s when the goal speed is above the start speed.</source>
        <translation>目標速度高於起始速度時，速度步幅必須大於 0 °/s。</translation>
    </message>
    <message>
        <source>The predicted margins must be finite numbers.</source>
        <translation>預測裕度必須為有限數值。</translation>
    </message>
    <message>
        <source>Commissioning</source>
        <translation>試運轉</translation>
    </message>
    <message>
        <source>Commissioning entry must be one of %1 (got &quot;%2&quot;).</source>
        <translation>試運轉紀錄必須為 %1 其中之一（收到「%2」）。</translation>
    </message>
    <message>
        <source>Audit field</source>
        <translation>稽核欄位</translation>
    </message>
    <message>
        <source>recording the commissioning</source>
        <translation>記錄試運轉</translation>
    </message>
    <message>
        <source>adding the gain set margins table</source>
        <translation>新增增益組裕度資料表</translation>
    </message>
</context>
<context>
    <name>softcpm::ReplayPlotWindow</name>
    <message>
        <source>Replay: %1</source>
        <translation>重播：%1</translation>
    </message>
    <message>
        <source>%1: %2 samples over %3 s (drag to zoom, right click to zoom out)</source>
        <translation>%1：%2 筆樣本，共 %3 秒（拖曳以放大，按右鍵縮小）</translation>
    </message>
    <message>
        <source>Angle and reference</source>
        <translation>角度與參考值</translation>
    </message>
    <message>
        <source>Angle (deg)</source>
        <translation>角度（°）</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>時間（秒）</translation>
    </message>
    <message>
        <source>Tracking error</source>
        <translation>追蹤誤差</translation>
    </message>
    <message>
        <source>Error (deg)</source>
        <translation>誤差（°）</translation>
    </message>
    <message>
        <source>Reference</source>
        <translation>參考值</translation>
    </message>
    <message>
        <source>Angle</source>
        <translation>角度</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>誤差</translation>
    </message>
    <message>
        <source>Replayed angle and reference</source>
        <translation>重播的角度與參考值</translation>
    </message>
    <message>
        <source>Replayed tracking error</source>
        <translation>重播的追蹤誤差</translation>
    </message>
</context>
<context>
    <name>softcpm::RigFactory</name>
    <message>
        <source>This device cannot be identified.</source>
        <translation>此裝置無法辨識。</translation>
    </message>
    <message>
        <source>No identified model is stored for this device.</source>
        <translation>此裝置沒有已儲存的辨識模型。</translation>
    </message>
    <message>
        <source>This factory reads no model files.</source>
        <translation>此工廠不讀取模型檔。</translation>
    </message>
    <message>
        <source>This factory stores no identified model.</source>
        <translation>此工廠不儲存已辨識的模型。</translation>
    </message>
</context>
<context>
    <name>softcpm::SessionHost</name>
    <message>
        <source>No session is running.</source>
        <translation>沒有執行中的療程。</translation>
    </message>
    <message>
        <source>Changing gains needs the engineer role.</source>
        <translation>變更增益需要工程師角色。</translation>
    </message>
    <message>
        <source>The gain change was applied but not recorded: %1</source>
        <translation>增益變更已套用但未記錄：%1</translation>
    </message>
    <message>
        <source>Recording failed: %1</source>
        <translation>記錄失敗：%1</translation>
    </message>
</context>
<context>
    <name>softcpm::SessionProgressPanel</name>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>Idle</source>
        <translation>閒置</translation>
    </message>
    <message>
        <source>Pre-start checks</source>
        <translation>啟動前檢查</translation>
    </message>
    <message>
        <source>Moving to the start</source>
        <translation>移動至起始位置</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>執行中</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>已暫停</translation>
    </message>
    <message>
        <source>Finishing</source>
        <translation>結束中</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>完成</translation>
    </message>
    <message>
        <source>Safe stop</source>
        <translation>安全停止</translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation>未知</translation>
    </message>
    <message>
        <source>Session progress</source>
        <translation>療程進度</translation>
    </message>
    <message>
        <source>State:</source>
        <translation>狀態：</translation>
    </message>
    <message>
        <source>Elapsed:</source>
        <translation>已經過：</translation>
    </message>
    <message>
        <source>Remaining:</source>
        <translation>剩餘：</translation>
    </message>
    <message>
        <source>Cycles:</source>
        <translation>循環數：</translation>
    </message>
    <message>
        <source>Range reached:</source>
        <translation>已達範圍：</translation>
    </message>
    <message>
        <source>Session state</source>
        <translation>療程狀態</translation>
    </message>
    <message>
        <source>Elapsed time</source>
        <translation>已經過時間</translation>
    </message>
    <message>
        <source>Remaining time</source>
        <translation>剩餘時間</translation>
    </message>
    <message>
        <source>Cycles done</source>
        <translation>已完成循環數</translation>
    </message>
    <message>
        <source>Range reached</source>
        <translation>已達範圍</translation>
    </message>
    <message>
        <source>Estimated from the planned session; pauses add to it.</source>
        <translation>依計畫療程估計；暫停時間會另外累加。</translation>
    </message>
    <message>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <source>No session</source>
        <translation>無療程</translation>
    </message>
    <message>
        <source>Preparing the device</source>
        <translation>正在準備裝置</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>已停止</translation>
    </message>
    <message>
        <source>about %1</source>
        <translation>約 %1</translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <source>%1 of about %2</source>
        <translation>%1 / 約 %2</translation>
    </message>
    <message>
        <source>set %1 to %2</source>
        <translation>設定 %1 至 %2</translation>
    </message>
    <message>
        <source>%1 to %2 (%3)</source>
        <translation>%1 至 %2（%3）</translation>
    </message>
    <message>
        <source>not yet (%1)</source>
        <translation>尚未（%1）</translation>
    </message>
</context>
<context>
    <name>softcpm::SessionRunner</name>
    <message>
        <source>Device configuration failed: %1</source>
        <translation>裝置設定失敗：%1</translation>
    </message>
    <message>
        <source>Device activation failed: %1</source>
        <translation>裝置啟動失敗：%1</translation>
    </message>
    <message>
        <source>No session is prepared.</source>
        <translation>沒有已準備好的療程。</translation>
    </message>
    <message>
        <source>The session cannot be recorded: %1</source>
        <translation>無法記錄此療程：%1</translation>
    </message>
    <message>
        <source>The control loop cannot start: %1</source>
        <translation>控制迴路無法啟動：%1</translation>
    </message>
    <message>
        <source>The session record could not be closed: %1</source>
        <translation>無法關閉療程紀錄：%1</translation>
    </message>
</context>
<context>
    <name>softcpm::SessionSetupPage</name>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>The session could not start: %1</source>
        <translation>療程無法開始：%1</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>病患</translation>
    </message>
    <message>
        <source>Searc&amp;h:</source>
        <translation>搜尋(&amp;H)：</translation>
    </message>
    <message>
        <source>record number or name</source>
        <translation>病歷號碼或姓名</translation>
    </message>
    <message>
        <source>Search patients</source>
        <translation>搜尋病患</translation>
    </message>
    <message>
        <source>&amp;Patient:</source>
        <translation>病患(&amp;P)：</translation>
    </message>
    <message>
        <source>The patient on the machine. Without a patient a session may only run on a simulated device (training).</source>
        <translation>在機器上的病患。未選病患時，療程只能在模擬裝置上執行（訓練）。</translation>
    </message>
    <message>
        <source>No patient (simulation training)</source>
        <translation>無病患（模擬訓練）</translation>
    </message>
    <message>
        <source>Joint si&amp;de:</source>
        <translation>關節側別(&amp;D)：</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>左側</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>右側</translation>
    </message>
    <message>
        <source>Joint side</source>
        <translation>關節側別</translation>
    </message>
    <message>
        <source>CPM motion</source>
        <translation>CPM 運動</translation>
    </message>
    <message>
        <source>&amp;Lower angle:</source>
        <translation>下限角度(&amp;L)：</translation>
    </message>
    <message>
        <source>&amp;Upper angle:</source>
        <translation>上限角度(&amp;U)：</translation>
    </message>
    <message>
        <source>&amp;Speed:</source>
        <translation>速度(&amp;S)：</translation>
    </message>
    <message>
        <source>Pause at lo&amp;wer end:</source>
        <translation>下端暫停(&amp;W)：</translation>
    </message>
    <message>
        <source>Pause at upp&amp;er end:</source>
        <translation>上端暫停(&amp;E)：</translation>
    </message>
    <message>
        <source>C&amp;ycles:</source>
        <translation>循環數(&amp;Y)：</translation>
    </message>
    <message>
        <source>Dura&amp;tion:</source>
        <translation>時長(&amp;T)：</translation>
    </message>
    <message>
        <source>&amp;Warm-up cycles:</source>
        <translation>暖身循環數(&amp;W)：</translation>
    </message>
    <message>
        <source>&amp;Rest angle:</source>
        <translation>休息角度(&amp;R)：</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source> deg/s</source>
        <translation> deg/s</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source> min</source>
        <translation> min</translation>
    </message>
    <message>
        <source>Lower angle in degrees</source>
        <translation>下限角度（度）</translation>
    </message>
    <message>
        <source>Upper angle in degrees</source>
        <translation>上限角度（度）</translation>
    </message>
    <message>
        <source>Speed in degrees per second</source>
        <translation>速度（度/秒）</translation>
    </message>
    <message>
        <source>Pause at the lower end in seconds</source>
        <translation>下端暫停（秒）</translation>
    </message>
    <message>
        <source>Pause at the upper end in seconds</source>
        <translation>上端暫停（秒）</translation>
    </message>
    <message>
        <source>Run for a number of cycles</source>
        <translation>依循環數執行</translation>
    </message>
    <message>
        <source>Number of cycles</source>
        <translation>循環數</translation>
    </message>
    <message>
        <source>Run for a duration</source>
        <translation>依時長執行</translation>
    </message>
    <message>
        <source>Duration in minutes</source>
        <translation>時長（分鐘）</translation>
    </message>
    <message>
        <source>Warm-up cycles</source>
        <translation>暖身循環數</translation>
    </message>
    <message>
        <source>Set a rest angle</source>
        <translation>設定休息角度</translation>
    </message>
    <message>
        <source>Rest angle in degrees</source>
        <translation>休息角度（度）</translation>
    </message>
    <message>
        <source>Where each cycle turns at the bottom; inside the machine&apos;s range and the prescription.</source>
        <translation>每個循環在底端折返的位置；須在機器範圍與處方範圍內。</translation>
    </message>
    <message>
        <source>Where each cycle turns at the top; at least %1 above the lower angle.</source>
        <translation>每個循環在頂端折返的位置；須比下限角度至少高 %1。</translation>
    </message>
    <message>
        <source>Cruise speed of each stroke, %1–%2 deg/s and at most the prescribed maximum.</source>
        <translation>每次行程的巡航速度，%1–%2 deg/s，且不超過處方最大值。</translation>
    </message>
    <message>
        <source>Rest at the lower end at the start of every cycle, 0–%1 s.</source>
        <translation>每個循環開始時於下端停留，0–%1 s。</translation>
    </message>
    <message>
        <source>Rest at the upper end, 0–%1 s.</source>
        <translation>於上端停留，0–%1 s。</translation>
    </message>
    <message>
        <source>Number of cycles, 1–%1.</source>
        <translation>循環數，1–%1。</translation>
    </message>
    <message>
        <source>Run time in minutes; the cycle in progress is completed.</source>
        <translation>執行時間（分鐘）；進行中的循環會完成。</translation>
    </message>
    <message>
        <source>Cycles over which the range widens from the centre to the full range, 0–%1.</source>
        <translation>範圍由中心逐步擴大至完整範圍的循環數，0–%1。</translation>
    </message>
    <message>
        <source>Where the joint goes before the start and after the end. Unset: 0° (or the nearest allowed angle).</source>
        <translation>關節在開始前與結束後所處的位置。未設定：0°（或最接近的允許角度）。</translation>
    </message>
    <message>
        <source>Presets of this patient</source>
        <translation>此病患的預設組</translation>
    </message>
    <message>
        <source>Saved presets</source>
        <translation>已儲存的預設組</translation>
    </message>
    <message>
        <source>L&amp;oad</source>
        <translation>載入(&amp;O)</translation>
    </message>
    <message>
        <source>Load the chosen preset</source>
        <translation>載入所選預設組</translation>
    </message>
    <message>
        <source>Dele&amp;te</source>
        <translation>刪除(&amp;T)</translation>
    </message>
    <message>
        <source>Delete the chosen preset</source>
        <translation>刪除所選預設組</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>名稱(&amp;N)：</translation>
    </message>
    <message>
        <source>Name of the preset to save</source>
        <translation>要儲存的預設組名稱</translation>
    </message>
    <message>
        <source>e.g. week 2, gentle</source>
        <translation>例如：第 2 週、輕柔</translation>
    </message>
    <message>
        <source>Sa&amp;ve preset</source>
        <translation>儲存預設組(&amp;V)</translation>
    </message>
    <message>
        <source>Save the fields as a preset</source>
        <translation>將欄位儲存為預設組</translation>
    </message>
    <message>
        <source>&amp;Start session</source>
        <translation>開始療程(&amp;S)</translation>
    </message>
    <message>
        <source>Start session</source>
        <translation>開始療程</translation>
    </message>
    <message>
        <source>Setup status</source>
        <translation>設定狀態</translation>
    </message>
    <message>
        <source>%1 · %2 · %3 %4</source>
        <translation>%1 · %2 · %3 %4</translation>
    </message>
    <message>
        <source>The patient list could not be read: %1</source>
        <translation>無法讀取病患清單：%1</translation>
    </message>
    <message>
        <source>The patient&apos;s record could not be read: %1</source>
        <translation>無法讀取病患紀錄：%1</translation>
    </message>
    <message>
        <source>Training on the simulated joint: the machine&apos;s range applies instead of a prescription.</source>
        <translation>在模擬關節上訓練：套用機器範圍而非處方。</translation>
    </message>
    <message>
        <source>Choose the patient on the machine.</source>
        <translation>請選擇在機器上的病患。</translation>
    </message>
    <message>
        <source>Record %1, %2, %3 %4.</source>
        <translation>病歷 %1，%2，%3 %4。</translation>
    </message>
    <message>
        <source>Prescription from %1: %2 to %3, at most %4 deg/s, %5 min per session.</source>
        <translation>%1 起的處方：%2 至 %3，最高 %4 deg/s，每次療程 %5 min。</translation>
    </message>
    <message>
        <source>No prescription is valid today.</source>
        <translation>今日沒有有效的處方。</translation>
    </message>
    <message>
        <source>Log in to start a session.</source>
        <translation>請登入以開始療程。</translation>
    </message>
    <message>
        <source>Choose a patient: only a simulated device may run without one (training).</source>
        <translation>請選擇病患：只有模擬裝置可在無病患時執行（訓練）。</translation>
    </message>
    <message>
        <source>This patient has no prescription valid today: a clinician must prescribe the range and speed first.</source>
        <translation>此病患今日沒有有效處方：須先由臨床人員開立範圍與速度。</translation>
    </message>
    <message>
        <source>Lower angle %1 is outside the machine&apos;s range %2 to %3</source>
        <translation>下限角度 %1 超出機器範圍 %2 至 %3</translation>
    </message>
    <message>
        <source>Lower angle %1 is below the prescription&apos;s %2</source>
        <translation>下限角度 %1 低於處方的 %2</translation>
    </message>
    <message>
        <source>Lower angle %1 exceeds the prescription&apos;s upper angle %2</source>
        <translation>下限角度 %1 超過處方的上限角度 %2</translation>
    </message>
    <message>
        <source>Upper angle %1 is outside the machine&apos;s range %2 to %3</source>
        <translation>上限角度 %1 超出機器範圍 %2 至 %3</translation>
    </message>
    <message>
        <source>Upper angle %1 exceeds the prescription&apos;s %2</source>
        <translation>上限角度 %1 超過處方的 %2</translation>
    </message>
    <message>
        <source>Upper angle %1 is below the prescription&apos;s lower angle %2</source>
        <translation>上限角度 %1 低於處方的下限角度 %2</translation>
    </message>
    <message>
        <source>Upper angle %1 must be at least %2 above the lower angle %3</source>
        <translation>上限角度 %1 須比下限角度 %3 至少高 %2</translation>
    </message>
    <message>
        <source>Speed must be %1–%2 deg/s</source>
        <translation>速度須為 %1–%2 deg/s</translation>
    </message>
    <message>
        <source>Speed %1 deg/s exceeds the prescription&apos;s maximum of %2 deg/s</source>
        <translation>速度 %1 deg/s 超過處方最大值 %2 deg/s</translation>
    </message>
    <message>
        <source>Cycles must be 1–%1</source>
        <translation>循環數須為 1–%1</translation>
    </message>
    <message>
        <source>Duration must be more than 0 and at most %1 min</source>
        <translation>時長須大於 0 且不超過 %1 min</translation>
    </message>
    <message>
        <source>Every cycle is a warm-up cycle: the full range is never reached</source>
        <translation>每個循環都是暖身循環：永遠不會達到完整範圍</translation>
    </message>
    <message>
        <source>Rest angle %1 is outside the machine&apos;s range %2 to %3</source>
        <translation>休息角度 %1 超出機器範圍 %2 至 %3</translation>
    </message>
    <message>
        <source>Rest angle %1 is outside the prescription&apos;s %2 to %3</source>
        <translation>休息角度 %1 超出處方範圍 %2 至 %3</translation>
    </message>
    <message>
        <source>Planned %1 exceeds the prescribed %2 min per session</source>
        <translation>計畫的 %1 超過處方每次療程 %2 min</translation>
    </message>
    <message>
        <source>fix the fields marked in red.</source>
        <translation>請修正紅色標示的欄位。</translation>
    </message>
    <message>
        <source>A session is in progress.</source>
        <translation>療程進行中。</translation>
    </message>
    <message>
        <source>A session is in progress: the settings are read-only.</source>
        <translation>療程進行中：設定為唯讀。</translation>
    </message>
    <message numerus="yes">
        <source>%n problem(s) to fix before the start. First: %1</source>
        <translation>
            <numerusform>開始前須修正 %n 個問題。第一個：%1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Ready: %n cycle(s), about %1.</source>
        <translation>
            <numerusform>就緒：%n 個循環，約 %1。</numerusform>
        </translation>
    </message>
    <message>
        <source>Training without a patient (simulated joint).</source>
        <translation>無病患訓練（模擬關節）。</translation>
    </message>
    <message>
        <source>Note: %1.</source>
        <translation>注意：%1。</translation>
    </message>
    <message>
        <source>Start the session with these settings.</source>
        <translation>以這些設定開始療程。</translation>
    </message>
    <message>
        <source>The session could not start: another one is running.</source>
        <translation>療程無法開始：另一個療程正在執行。</translation>
    </message>
    <message>
        <source>The presets could not be read: %1</source>
        <translation>無法讀取預設組：%1</translation>
    </message>
    <message>
        <source>Preset name: 1–100 characters.</source>
        <translation>預設組名稱：1–100 個字元。</translation>
    </message>
    <message>
        <source>The preset was not saved: %1</source>
        <translation>預設組未儲存：%1</translation>
    </message>
    <message>
        <source>Preset “%1” saved.</source>
        <translation>已儲存預設組「%1」。</translation>
    </message>
    <message>
        <source>Preset “%1” loaded.</source>
        <translation>已載入預設組「%1」。</translation>
    </message>
    <message>
        <source>The preset no longer exists.</source>
        <translation>此預設組已不存在。</translation>
    </message>
    <message>
        <source>The preset could not be read: %1</source>
        <translation>無法讀取預設組：%1</translation>
    </message>
    <message>
        <source>The preset was not deleted: %1</source>
        <translation>預設組未刪除：%1</translation>
    </message>
    <message>
        <source>Preset “%1” deleted.</source>
        <translation>已刪除預設組「%1」。</translation>
    </message>
    <message>
        <source>Therapy plan</source>
        <translation>治療計畫</translation>
    </message>
    <message>
        <source>Use the plan&apos;s &amp;proposal</source>
        <translation>使用計畫的建議(&amp;P)</translation>
    </message>
    <message>
        <source>Put the plan&apos;s proposed range and speed into the fields</source>
        <translation>將計畫建議的範圍與速度填入欄位</translation>
    </message>
    <message>
        <source>The range and speed the plan proposes for this session, from the last session&apos;s recorded results. Start records the proposal and what you accepted.</source>
        <translation>計畫依上次療程記錄的結果為本次療程建議的範圍與速度。開始時會記錄建議與您採用的設定。</translation>
    </message>
    <message>
        <source>The therapy plan could not be read: %1</source>
        <translation>無法讀取治療計畫：%1</translation>
    </message>
    <message>
        <source>the first session of the plan: its start settings</source>
        <translation>計畫的第一次療程：其起始設定</translation>
    </message>
    <message>
        <source>widened from the range session %1 reached</source>
        <translation>由療程 %1 實際達到的範圍擴大</translation>
    </message>
    <message>
        <source>the goal is reached: its settings again</source>
        <translation>已達目標：再次使用其設定</translation>
    </message>
    <message>
        <source>reverse on load</source>
        <translation>受阻反轉</translation>
    </message>
    <message>
        <source>a patient stop</source>
        <translation>病患停止</translation>
    </message>
    <message>
        <source>it did not complete</source>
        <translation>未完成</translation>
    </message>
    <message>
        <source>held at the settings of session %1 (%2)</source>
        <translation>維持療程 %1 的設定（%2）</translation>
    </message>
    <message>
        <source>Plan step %1 of %2: range %3 to %4, %5 deg/s; %6.</source>
        <translation>計畫步驟 %1／%2：範圍 %3 至 %4，%5 °/s；%6。</translation>
    </message>
    <message>
        <source>The fields hold the proposal: Start accepts it.</source>
        <translation>欄位為建議值：開始即採用。</translation>
    </message>
    <message>
        <source>Changed from the proposal: Start records the change with the proposal in the audit log.</source>
        <translation>已偏離建議：開始時會將變更連同建議記入稽核紀錄。</translation>
    </message>
    <message>
        <source>Pause at the lower end must be %1–%2 s</source>
        <translation>下端暫停須為 %1–%2 s</translation>
    </message>
    <message>
        <source>Pause at the upper end must be %1–%2 s</source>
        <translation>上端暫停須為 %1–%2 s</translation>
    </message>
    <message>
        <source>Warm-up must be %1–%2 cycles</source>
        <translation>暖身須為 %1–%2 個循環</translation>
    </message>
    <message>
        <source>This machine&apos;s range limit %1 is outside %2 to %3</source>
        <translation>本機的範圍上限 %1 超出 %2 至 %3</translation>
    </message>
    <message>
        <source>The prescription&apos;s lower angle %1 is outside this machine&apos;s range %2 to %3</source>
        <translation>處方的下限角度 %1 超出本機範圍 %2 至 %3</translation>
    </message>
    <message>
        <source>The prescription&apos;s range %1 to %2 is narrower than %3</source>
        <translation>處方範圍 %1 至 %2 窄於 %3</translation>
    </message>
    <message>
        <source>The prescription&apos;s upper angle %1 is outside this machine&apos;s range %2 to %3</source>
        <translation>處方的上限角度 %1 超出本機範圍 %2 至 %3</translation>
    </message>
    <message>
        <source>The prescription&apos;s maximum speed %1 deg/s is outside %2–%3 deg/s</source>
        <translation>處方最大速度 %1 deg/s 超出 %2–%3 deg/s</translation>
    </message>
    <message>
        <source>The session settings are invalid: %1</source>
        <translation>療程設定無效：%1</translation>
    </message>
</context>
<context>
    <name>softcpm::SessionsPage</name>
    <message>
        <source>&amp;Sessions</source>
        <translation>療程紀錄(&amp;S)</translation>
    </message>
    <message>
        <source>P&amp;rogress</source>
        <translation>進展(&amp;R)</translation>
    </message>
    <message>
        <source>Show recent sessions of &amp;all patients</source>
        <translation>顯示所有病患的最近療程(&amp;A)</translation>
    </message>
    <message>
        <source>Show recent sessions of all patients</source>
        <translation>顯示所有病患的最近療程</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>開始</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>病患</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>時長</translation>
    </message>
    <message>
        <source>User</source>
        <translation>使用者</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>裝置</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>控制器</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>狀態</translation>
    </message>
    <message>
        <source>Range reached</source>
        <translation>達到範圍</translation>
    </message>
    <message>
        <source>RMS error</source>
        <translation>RMS 誤差</translation>
    </message>
    <message>
        <source>Recorded sessions</source>
        <translation>已記錄的療程</translation>
    </message>
    <message>
        <source>&amp;Export CSV/JSON…</source>
        <translation>匯出 CSV/JSON(&amp;E)…</translation>
    </message>
    <message>
        <source>Export the session as CSV and JSON</source>
        <translation>將療程匯出為 CSV 與 JSON</translation>
    </message>
    <message>
        <source>Writes samples.csv, events.csv and session.json</source>
        <translation>寫入 samples.csv、events.csv 與 session.json</translation>
    </message>
    <message>
        <source>PDF re&amp;port…</source>
        <translation>PDF 報告(&amp;P)…</translation>
    </message>
    <message>
        <source>Write the session&apos;s PDF report</source>
        <translation>寫入療程的 PDF 報告</translation>
    </message>
    <message>
        <source>&amp;Import CSV for replay…</source>
        <translation>匯入 CSV 以重播(&amp;I)…</translation>
    </message>
    <message>
        <source>Import a samples CSV for replay</source>
        <translation>匯入樣本 CSV 以重播</translation>
    </message>
    <message>
        <source>Working</source>
        <translation>處理中</translation>
    </message>
    <message>
        <source>Export status</source>
        <translation>匯出狀態</translation>
    </message>
    <message>
        <source>Recent sessions (all patients)</source>
        <translation>最近療程（所有病患）</translation>
    </message>
    <message>
        <source>Sessions of %1</source>
        <translation>%1 的療程</translation>
    </message>
    <message>
        <source>training</source>
        <translation>訓練</translation>
    </message>
    <message>
        <source>running</source>
        <translation>進行中</translation>
    </message>
    <message>
        <source>SIM: %1</source>
        <translation>模擬：%1</translation>
    </message>
    <message>
        <source>Simulated joint: no patient was treated</source>
        <translation>模擬關節：未治療任何病患</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <source>completed</source>
        <translation>已完成</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>已停止</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>已中止</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>已中斷</translation>
    </message>
    <message>
        <source>The program ended while this session was recorded</source>
        <translation>記錄此療程時程式已結束</translation>
    </message>
    <message>
        <source>Ended in the safe state (fault or emergency stop)</source>
        <translation>以安全狀態結束（故障或緊急停止）</translation>
    </message>
    <message>
        <source>%1° (%2° to %3°)</source>
        <translation>%1°（%2° 至 %3°）</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>Export session %1 into</source>
        <translation>匯出療程 %1 至</translation>
    </message>
    <message>
        <source>Exporting session %1…</source>
        <translation>正在匯出療程 %1…</translation>
    </message>
    <message>
        <source>PDF report of session %1</source>
        <translation>療程 %1 的 PDF 報告</translation>
    </message>
    <message>
        <source>PDF files (*.pdf)</source>
        <translation>PDF 檔案 (*.pdf)</translation>
    </message>
    <message>
        <source>Writing the report of session %1…</source>
        <translation>正在寫入療程 %1 的報告…</translation>
    </message>
    <message>
        <source>Report of session %1 written to %2.</source>
        <translation>療程 %1 的報告已寫入 %2。</translation>
    </message>
    <message>
        <source>Samples CSV to replay</source>
        <translation>要重播的樣本 CSV</translation>
    </message>
    <message>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>CSV 檔案 (*.csv);;所有檔案 (*)</translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation>正在讀取 %1…</translation>
    </message>
    <message>
        <source>%1: %2 samples opened for replay.</source>
        <translation>%1：已開啟 %2 筆樣本供重播。</translation>
    </message>
    <message>
        <source>%1 (simulated)</source>
        <translation>%1（模擬）</translation>
    </message>
    <message>
        <source>Session time in the simulation; wall clock %1</source>
        <translation>模擬中的療程時間；時鐘時間 %1</translation>
    </message>
    <message numerus="yes">
        <source>Session %1 exported to %2 without %n damaged sample block(s): %3</source>
        <translation>
            <numerusform>療程 %1 已匯出至 %2，缺少 %n 個損壞的取樣區塊：%3</numerusform>
        </translation>
    </message>
    <message>
        <source>Session %1 exported to %2 (samples.csv, events.csv, session.json, session.h5).</source>
        <translation>療程 %1 已匯出至 %2（samples.csv、events.csv、session.json、session.h5）。</translation>
    </message>
    <message>
        <source>Ar&amp;chive older…</source>
        <translation>封存較舊療程(&amp;C)…</translation>
    </message>
    <message>
        <source>Archive the samples of older sessions</source>
        <translation>封存較舊療程的樣本</translation>
    </message>
    <message>
        <source>Moves the samples of sessions started before a date into one archive file each; the sessions, metrics and events stay</source>
        <translation>將某日期之前開始的療程樣本各自移至一個封存檔；療程、指標與事件保留</translation>
    </message>
    <message>
        <source>Res&amp;tore…</source>
        <translation>還原(&amp;T)…</translation>
    </message>
    <message>
        <source>Restore a session&apos;s samples from its archive file</source>
        <translation>從封存檔還原療程的樣本</translation>
    </message>
    <message>
        <source>%1, archived</source>
        <translation>%1，已封存</translation>
    </message>
    <message>
        <source>The samples are in %1 (archived %2); Restore puts them back</source>
        <translation>樣本位於 %1（封存於 %2）；「還原」可將其放回</translation>
    </message>
    <message>
        <source>Archiving sessions needs the administrator role.</source>
        <translation>封存療程需要管理員角色。</translation>
    </message>
    <message>
        <source>Archive older sessions</source>
        <translation>封存較舊療程</translation>
    </message>
    <message>
        <source>Sessions started &amp;before:</source>
        <translation>開始於此日期之前的療程(&amp;B)：</translation>
    </message>
    <message>
        <source>Archive folder</source>
        <translation>封存資料夾</translation>
    </message>
    <message>
        <source>Archive: the date %1 is in the future (today or earlier).</source>
        <translation>封存：日期 %1 在未來（須為今天或更早）。</translation>
    </message>
    <message numerus="yes">
        <source>Move the samples of %n session(s) started before %1 into %2? The sessions, their metrics and events stay in the records.</source>
        <translation>
            <numerusform>將 %1 之前開始的 %n 個療程的樣本移至 %2？療程及其指標與事件仍保留在紀錄中。</numerusform>
        </translation>
    </message>
    <message>
        <source>Archiving sessions started before %1…</source>
        <translation>正在封存 %1 之前開始的療程…</translation>
    </message>
    <message>
        <source>Archiving session %1 (%2 of %3)…</source>
        <translation>正在封存療程 %1（第 %2 個，共 %3 個）…</translation>
    </message>
    <message numerus="yes">
        <source>%n session(s) archived to %1.</source>
        <translation>
            <numerusform>已將 %n 個療程封存至 %1。</numerusform>
        </translation>
    </message>
    <message>
        <source>Restoring sessions needs the administrator role.</source>
        <translation>還原療程需要管理員角色。</translation>
    </message>
    <message>
        <source>Session archive to restore</source>
        <translation>要還原的療程封存檔</translation>
    </message>
    <message>
        <source>SoftCPM archives (*%1);;All files (*)</source>
        <translation>SoftCPM 封存檔 (*%1);;所有檔案 (*)</translation>
    </message>
    <message>
        <source>Restoring %1…</source>
        <translation>正在還原 %1…</translation>
    </message>
    <message>
        <source>The samples of session %1 were restored from %2.</source>
        <translation>已從 %2 還原療程 %1 的樣本。</translation>
    </message>
</context>
<context>
    <name>softcpm::SettingsDialog</name>
    <message>
        <source>Language: the translation for %1 is missing.</source>
        <translation>語言：缺少 %1 的翻譯。</translation>
    </message>
    <message>
        <source>Records database file</source>
        <translation>病歷資料庫檔案</translation>
    </message>
    <message>
        <source>SQLite databases (*.sqlite *.db);;All files (*)</source>
        <translation>SQLite 資料庫 (*.sqlite *.db);;所有檔案 (*)</translation>
    </message>
    <message>
        <source>Device config file</source>
        <translation>裝置設定檔</translation>
    </message>
    <message>
        <source>JSON files (*.json);;All files (*)</source>
        <translation>JSON 檔案 (*.json);;所有檔案 (*)</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>設定</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>語言</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>語言(&amp;L)：</translation>
    </message>
    <message>
        <source>Interface language</source>
        <translation>介面語言</translation>
    </message>
    <message>
        <source>Switches at once and is remembered</source>
        <translation>立即切換並記住</translation>
    </message>
    <message>
        <source>Records database</source>
        <translation>病歷資料庫</translation>
    </message>
    <message>
        <source>&amp;SQLite file on this computer</source>
        <translation>本機 SQLite 檔案(&amp;S)</translation>
    </message>
    <message>
        <source>SQLite file on this computer</source>
        <translation>本機 SQLite 檔案</translation>
    </message>
    <message>
        <source>PostgreSQL server</source>
        <translation>PostgreSQL 伺服器</translation>
    </message>
    <message>
        <source>&amp;File:</source>
        <translation>檔案(&amp;F)：</translation>
    </message>
    <message>
        <source>SQLite database file</source>
        <translation>SQLite 資料庫檔案</translation>
    </message>
    <message>
        <source>&amp;Browse…</source>
        <translation>瀏覽(&amp;B)…</translation>
    </message>
    <message>
        <source>Choose the SQLite database file</source>
        <translation>選擇 SQLite 資料庫檔案</translation>
    </message>
    <message>
        <source>&amp;Host:</source>
        <translation>主機(&amp;H)：</translation>
    </message>
    <message>
        <source>PostgreSQL host</source>
        <translation>PostgreSQL 主機</translation>
    </message>
    <message>
        <source>P&amp;ort:</source>
        <translation>連接埠(&amp;O)：</translation>
    </message>
    <message>
        <source>PostgreSQL port</source>
        <translation>PostgreSQL 連接埠</translation>
    </message>
    <message>
        <source>1 to 65535 (PostgreSQL&apos;s default: 5432)</source>
        <translation>1 至 65535（PostgreSQL 預設：5432）</translation>
    </message>
    <message>
        <source>&amp;Database:</source>
        <translation>資料庫(&amp;D)：</translation>
    </message>
    <message>
        <source>PostgreSQL database name</source>
        <translation>PostgreSQL 資料庫名稱</translation>
    </message>
    <message>
        <source>&amp;User:</source>
        <translation>使用者(&amp;U)：</translation>
    </message>
    <message>
        <source>PostgreSQL user</source>
        <translation>PostgreSQL 使用者</translation>
    </message>
    <message>
        <source>A change of the database takes effect at the next start of SoftCPM.</source>
        <translation>資料庫的變更將於下次啟動 SoftCPM 時生效。</translation>
    </message>
    <message>
        <source>Security</source>
        <translation>安全性</translation>
    </message>
    <message>
        <source>Automatic logoff &amp;after:</source>
        <translation>自動登出時間(&amp;A)：</translation>
    </message>
    <message>
        <source> min</source>
        <translation> 分鐘</translation>
    </message>
    <message>
        <source>never</source>
        <translation>永不</translation>
    </message>
    <message>
        <source>Automatic logoff after minutes of inactivity</source>
        <translation>無操作幾分鐘後自動登出</translation>
    </message>
    <message>
        <source>0 to %1 minutes without input; 0: never</source>
        <translation>無操作 0 至 %1 分鐘；0：永不</translation>
    </message>
    <message>
        <source>Device (engineers)</source>
        <translation>裝置（工程師）</translation>
    </message>
    <message>
        <source>D&amp;evice:</source>
        <translation>裝置(&amp;E)：</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>裝置</translation>
    </message>
    <message>
        <source>sim, modbus://HOST:PORT or comedi:/dev/comediN</source>
        <translation>sim、modbus://HOST:PORT 或 comedi:/dev/comediN</translation>
    </message>
    <message>
        <source>&amp;Config file:</source>
        <translation>設定檔(&amp;C)：</translation>
    </message>
    <message>
        <source>default</source>
        <translation>預設</translation>
    </message>
    <message>
        <source>Choose the device config file</source>
        <translation>選擇裝置設定檔</translation>
    </message>
    <message>
        <source>A new device is used at once when no session runs, otherwise at the next start. A new config file is used at the next start.</source>
        <translation>若無療程進行中，新裝置會立即使用，否則於下次啟動時使用。新的設定檔於下次啟動時使用。</translation>
    </message>
    <message>
        <source>The stored database location is invalid: %1</source>
        <translation>已儲存的資料庫位置無效：%1</translation>
    </message>
    <message>
        <source>Database file: give the path of the SQLite file.</source>
        <translation>資料庫檔案：請輸入 SQLite 檔案的路徑。</translation>
    </message>
    <message>
        <source>Host: give the PostgreSQL server&apos;s host name or address.</source>
        <translation>主機：請輸入 PostgreSQL 伺服器的主機名稱或位址。</translation>
    </message>
    <message>
        <source>Database: give the name of the PostgreSQL database.</source>
        <translation>資料庫：請輸入 PostgreSQL 資料庫名稱。</translation>
    </message>
    <message>
        <source>User: give the PostgreSQL user name.</source>
        <translation>使用者：請輸入 PostgreSQL 使用者名稱。</translation>
    </message>
    <message>
        <source>Automatic logoff: %1 min is outside 0 to %2 min.</source>
        <translation>自動登出：%1 分鐘超出 0 至 %2 分鐘的範圍。</translation>
    </message>
    <message>
        <source>Device: %1</source>
        <translation>裝置：%1</translation>
    </message>
    <message>
        <source>Device switched to %1.</source>
        <translation>已切換裝置為 %1。</translation>
    </message>
    <message>
        <source>The device %1 is used at the next start (a session runs).</source>
        <translation>裝置 %1 將於下次啟動時使用（療程進行中）。</translation>
    </message>
    <message>
        <source>The settings could not be saved (%1).</source>
        <translation>無法儲存設定（%1）。</translation>
    </message>
    <message>
        <source>The records database changes at the next start.</source>
        <translation>病歷資料庫將於下次啟動時變更。</translation>
    </message>
    <message>
        <source>&amp;PostgreSQL server (shared by several stations)</source>
        <translation>PostgreSQL 伺服器（多個工作站共用）(&amp;P)</translation>
    </message>
    <message>
        <source>B&amp;rowse…</source>
        <translation>瀏覽(&amp;R)…</translation>
    </message>
    <message>
        <source>The password is not stored here: PostgreSQL takes it from the environment variable PGPASSWORD or from the file ~/.pgpass (readable only by you, chmod 600; one line HOST:PORT:DATABASE:USER:PASSWORD).</source>
        <translation>密碼不會儲存在此：PostgreSQL 從環境變數 PGPASSWORD 或檔案 ~/.pgpass 取得（僅您可讀，chmod 600；每行 HOST:PORT:DATABASE:USER:PASSWORD）。</translation>
    </message>
</context>
<context>
    <name>softcpm::TherapyPlanDialog</name>
    <message>
        <source>Therapy plan</source>
        <translation>治療計畫</translation>
    </message>
    <message>
        <source>Prescription from %1: %2 to %3 °, at most %4 °/s. The plan proposes each session&apos;s range and speed from the last session&apos;s results, inside it.</source>
        <translation>處方自 %1：%2 至 %3 °，最高 %4 °/s。計畫依上次療程結果在處方內建議每次療程的範圍與速度。</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source> °/s</source>
        <translation> °/s</translation>
    </message>
    <message>
        <source>Start &amp;lower angle:</source>
        <translation>起始下限角度(&amp;L)：</translation>
    </message>
    <message>
        <source>Start &amp;upper angle:</source>
        <translation>起始上限角度(&amp;U)：</translation>
    </message>
    <message>
        <source>Start &amp;speed:</source>
        <translation>起始速度(&amp;S)：</translation>
    </message>
    <message>
        <source>&amp;Goal lower angle:</source>
        <translation>目標下限角度(&amp;G)：</translation>
    </message>
    <message>
        <source>Goal upp&amp;er angle:</source>
        <translation>目標上限角度(&amp;E)：</translation>
    </message>
    <message>
        <source>Goal spee&amp;d:</source>
        <translation>目標速度(&amp;D)：</translation>
    </message>
    <message>
        <source>&amp;Range step (each end, per session):</source>
        <translation>範圍步幅（每端，每次療程）(&amp;R)：</translation>
    </message>
    <message>
        <source>Speed ste&amp;p (per session):</source>
        <translation>速度步幅（每次療程）(&amp;P)：</translation>
    </message>
    <message>
        <source>Hold after a re&amp;verse on load</source>
        <translation>受阻反轉後維持(&amp;V)</translation>
    </message>
    <message>
        <source>Hold after a patient s&amp;top</source>
        <translation>病患停止後維持(&amp;T)</translation>
    </message>
    <message>
        <source>Hold after a session that did &amp;not complete</source>
        <translation>療程未完成後維持(&amp;N)</translation>
    </message>
</context>
<context>
    <name>softcpm::TrainingPanel</name>
    <message>
        <source>torque pulse ended</source>
        <translation>扭矩脈衝結束</translation>
    </message>
    <message>
        <source>patient released the stop button</source>
        <translation>病患已放開停止按鈕</translation>
    </message>
    <message>
        <source>simulated patient for the next session: %1</source>
        <translation>下一療程的模擬病患：%1</translation>
    </message>
    <message>
        <source>session started (simulated patient: %1)</source>
        <translation>療程已開始（模擬病患：%1）</translation>
    </message>
    <message>
        <source>session ended</source>
        <translation>療程已結束</translation>
    </message>
    <message>
        <source>typical limb</source>
        <translation>一般肢體</translation>
    </message>
    <message>
        <source>light limb</source>
        <translation>較輕肢體</translation>
    </message>
    <message>
        <source>heavy limb</source>
        <translation>較重肢體</translation>
    </message>
    <message>
        <source>stiff joint</source>
        <translation>僵硬關節</translation>
    </message>
    <message>
        <source>spastic (bursts)</source>
        <translation>痙攣（陣發）</translation>
    </message>
    <message>
        <source>resisting patient</source>
        <translation>抗拒的病患</translation>
    </message>
    <message>
        <source>refused: training injections work only on the simulated device</source>
        <translation>已拒絕：訓練注入僅能用於模擬裝置</translation>
    </message>
    <message>
        <source>refused: start a session first</source>
        <translation>已拒絕：請先開始療程</translation>
    </message>
    <message>
        <source>torque pulse %1 N·m for %2 s</source>
        <translation>扭矩脈衝 %1 N·m，持續 %2 s</translation>
    </message>
    <message>
        <source>angle sensor offset by %1 deg</source>
        <translation>角度感測器偏移 %1 deg</translation>
    </message>
    <message>
        <source>refused: %1 could not be injected</source>
        <translation>已拒絕：無法注入 %1</translation>
    </message>
    <message>
        <source>state %1 → %2</source>
        <translation>狀態 %1 → %2</translation>
    </message>
    <message>
        <source>fault %1 (value %2, limit %3)</source>
        <translation>故障 %1（數值 %2，限制 %3）</translation>
    </message>
    <message>
        <source>reverse on load: the patient resisted with %1 N·m (threshold %2)</source>
        <translation>負載反轉：病患以 %1 N·m 抵抗（閾值 %2）</translation>
    </message>
    <message>
        <source>patient stop button</source>
        <translation>病患停止按鈕</translation>
    </message>
    <message>
        <source> — %1 s after the injection</source>
        <translation> — 注入後 %1 s</translation>
    </message>
    <message>
        <source>machine [t = %1 s]: %2</source>
        <translation>機器 [t = %1 s]：%2</translation>
    </message>
    <message>
        <source>&amp;Disturbance torque pulse</source>
        <translation>干擾扭矩脈衝(&amp;D)</translation>
    </message>
    <message>
        <source>Angle sensor &amp;stuck</source>
        <translation>角度感測器卡住(&amp;S)</translation>
    </message>
    <message>
        <source>Angle sensor &amp;out of range</source>
        <translation>角度感測器超出範圍(&amp;O)</translation>
    </message>
    <message>
        <source>Angle sensor o&amp;ffset</source>
        <translation>角度感測器偏移(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Valve a stuck</source>
        <translation>閥 a 卡住(&amp;V)</translation>
    </message>
    <message>
        <source>Muscle a &amp;leak</source>
        <translation>肌肉 a 洩漏(&amp;L)</translation>
    </message>
    <message>
        <source>&amp;Pressure spike</source>
        <translation>壓力突波(&amp;P)</translation>
    </message>
    <message>
        <source>DA&amp;Q loss (read errors)</source>
        <translation>DAQ 中斷（讀取錯誤）(&amp;Q)</translation>
    </message>
    <message>
        <source>Patient s&amp;top button</source>
        <translation>病患停止按鈕(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;Clear fault</source>
        <translation>清除故障(&amp;C)</translation>
    </message>
    <message>
        <source>the controller rejects the push and keeps tracking; a pulse against the motion beyond the reverse-on-load threshold (3 N·m by default) turns the stroke around.</source>
        <translation>控制器會抵抗推力並持續追蹤；與運動方向相反且超過負載反轉閾值（預設 3 N·m）的脈衝會使行程反轉。</translation>
    </message>
    <message>
        <source>the supervisor detects the frozen reading (sensor_stuck) within 0.1 s of the reference moving and stops safely: valves hold, the limb stays put.</source>
        <translation>監控器在參考值移動後 0.1 s 內偵測到凍結的讀值（sensor_stuck）並安全停止：閥門保持，肢體維持不動。</translation>
    </message>
    <message>
        <source>the supervisor stops safely on the same tick (sensor_out_of_range, within 1 ms): valves hold.</source>
        <translation>監控器在同一個週期內安全停止（sensor_out_of_range，1 ms 內）：閥門保持。</translation>
    </message>
    <message>
        <source>nothing can detect this from the angle alone: the controller follows the wrong reading, so the real joint is off by the offset; the range check stops the session if the reading leaves the prescribed range. Only calibration finds it.</source>
        <translation>僅憑角度無法偵測此情況：控制器跟隨錯誤讀值，因此實際關節會偏移該量；若讀值離開處方範圍，範圍檢查會停止療程。只有校正才能發現。</translation>
    </message>
    <message>
        <source>the measured pressure stops following the command; the supervisor stops safely within 0.3 s (pressure_not_following).</source>
        <translation>量測壓力不再跟隨指令；監控器在 0.3 s 內安全停止（pressure_not_following）。</translation>
    </message>
    <message>
        <source>muscle a&apos;s pressure falls to half; the supervisor stops safely within 0.3 s (pressure_not_following).</source>
        <translation>肌肉 a 的壓力降至一半；監控器在 0.3 s 內安全停止（pressure_not_following）。</translation>
    </message>
    <message>
        <source>the supervisor stops safely on the same tick (pressure_limit): both valves are equalised at p0.</source>
        <translation>監控器在同一個週期內安全停止（pressure_limit）：兩個閥門均衡於 p0。</translation>
    </message>
    <message>
        <source>three failed reads in a row (3 ms): the supervisor stops safely (device_read_error) and the valves hold their last commands.</source>
        <translation>連續三次讀取失敗（3 ms）：監控器安全停止（device_read_error），閥門保持最後的指令。</translation>
    </message>
    <message>
        <source>the session stops (or reverses, as set for this session) at once.</source>
        <translation>療程立即停止（或依本療程設定反轉）。</translation>
    </message>
    <message>
        <source>the device works normally again; a safe stop stays until acknowledged.</source>
        <translation>裝置恢復正常運作；安全停止會持續到確認為止。</translation>
    </message>
    <message>
        <source>Training mode needs the simulated device: start SoftCPM in simulation to practise the safety reactions.</source>
        <translation>訓練模式需要模擬裝置：請以模擬模式啟動 SoftCPM 以練習安全反應。</translation>
    </message>
    <message>
        <source>Simulated &amp;patient (next session):</source>
        <translation>模擬病患（下一療程）(&amp;P)：</translation>
    </message>
    <message>
        <source>Simulated patient</source>
        <translation>模擬病患</translation>
    </message>
    <message>
        <source>A light limb (60 % of the reference mass): the controller still tracks.</source>
        <translation>較輕肢體（參考質量的 60 %）：控制器仍可追蹤。</translation>
    </message>
    <message>
        <source>A heavy limb (160 %): more pressure difference to hold it; still tracked.</source>
        <translation>較重肢體（160 %）：需要更大的壓力差來支撐；仍可追蹤。</translation>
    </message>
    <message>
        <source>A stiff joint: much more friction and damping; tracking lags a little.</source>
        <translation>僵硬關節：摩擦與阻尼大幅增加；追蹤略有延遲。</translation>
    </message>
    <message>
        <source>Spastic bursts push the limb down for 1.5 s every 6 s; watch the error and the controller&apos;s reaction.</source>
        <translation>痙攣陣發每 6 s 將肢體向下推 1.5 s；請觀察誤差與控制器的反應。</translation>
    </message>
    <message>
        <source>The patient holds the limb down: upward strokes trigger reverse-on-load.</source>
        <translation>病患將肢體向下壓住：向上行程會觸發負載反轉。</translation>
    </message>
    <message>
        <source>The reference limb of the simulator.</source>
        <translation>模擬器的參考肢體。</translation>
    </message>
    <message>
        <source>Inject during the run</source>
        <translation>執行中注入</translation>
    </message>
    <message>
        <source>Pulse &amp;torque:</source>
        <translation>脈衝扭矩(&amp;T)：</translation>
    </message>
    <message>
        <source>Pulse torque</source>
        <translation>脈衝扭矩</translation>
    </message>
    <message>
        <source>Positive raises the limb; -10 to 10 N·m.</source>
        <translation>正值抬升肢體；-10 至 10 N·m。</translation>
    </message>
    <message>
        <source>Pulse d&amp;uration:</source>
        <translation>脈衝時長(&amp;U)：</translation>
    </message>
    <message>
        <source>Pulse duration</source>
        <translation>脈衝時長</translation>
    </message>
    <message>
        <source>Angle off&amp;set:</source>
        <translation>角度偏移(&amp;S)：</translation>
    </message>
    <message>
        <source>Angle offset</source>
        <translation>角度偏移</translation>
    </message>
    <message>
        <source>Expected: %1</source>
        <translation>預期：%1</translation>
    </message>
    <message>
        <source>What was injected and what the machine did:</source>
        <translation>注入了什麼，以及機器如何反應：</translation>
    </message>
    <message>
        <source>Training log</source>
        <translation>訓練日誌</translation>
    </message>
    <message>
        <source>injected [t = %1 s]: %2. Expected: %3</source>
        <translation>已注入 [t = %1 s]：%2。預期：%3</translation>
    </message>
</context>
<context>
    <name>softcpm::TuningPanel</name>
    <message>
        <source>Cannot list the parameters of %1: %2</source>
        <translation>無法列出 %1 的參數：%2</translation>
    </message>
    <message>
        <source>Cannot read the gain sets: %1</source>
        <translation>無法讀取增益組：%1</translation>
    </message>
    <message>
        <source>Changing gains needs the engineer role.</source>
        <translation>變更增益需要工程師角色。</translation>
    </message>
    <message>
        <source>Apply live works only while a session runs; use &quot;Use for next session&quot; instead.</source>
        <translation>即時套用僅能在療程執行時使用；請改用「用於下一療程」。</translation>
    </message>
    <message>
        <source>The running session uses the %1 controller; choose %1 to tune it live.</source>
        <translation>執行中的療程使用 %1 控制器；請選擇 %1 以即時調校。</translation>
    </message>
    <message>
        <source>Applied live at the next tick: %1.</source>
        <translation>已於下一個週期即時套用：%1。</translation>
    </message>
    <message>
        <source>Cannot change during a session (takes effect with the next session): %1.</source>
        <translation>療程期間無法變更（於下一療程生效）：%1。</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>已拒絕：%1</translation>
    </message>
    <message>
        <source>Nothing to apply: every value equals the one in effect.</source>
        <translation>無需套用：所有數值皆與目前生效值相同。</translation>
    </message>
    <message>
        <source>The next session uses these gains, but the audit log could not be written: %1</source>
        <translation>下一療程將使用這些增益，但無法寫入稽核日誌：%1</translation>
    </message>
    <message>
        <source>The next session uses the %1 controller with these gains (no value changed).</source>
        <translation>下一療程將使用 %1 控制器及這些增益（無數值變更）。</translation>
    </message>
    <message numerus="yes">
        <source>The next session uses the %1 controller with %n changed value(s).</source>
        <translation>
            <numerusform>下一療程將使用 %1 控制器，並變更 %n 個數值。</numerusform>
        </translation>
    </message>
    <message>
        <source>Reverted to the values in effect.</source>
        <translation>已還原為目前生效的數值。</translation>
    </message>
    <message>
        <source>Default values in the editors; apply them or use them for the next session.</source>
        <translation>編輯欄已填入預設值；可套用或用於下一療程。</translation>
    </message>
    <message>
        <source>Saving gain sets needs the engineer role.</source>
        <translation>儲存增益組需要工程師角色。</translation>
    </message>
    <message>
        <source>Gain set name: 1 to 100 characters.</source>
        <translation>增益組名稱：1 至 100 個字元。</translation>
    </message>
    <message>
        <source>No records database: gain sets cannot be saved.</source>
        <translation>無紀錄資料庫：無法儲存增益組。</translation>
    </message>
    <message>
        <source>Gain set not saved: %1</source>
        <translation>增益組未儲存：%1</translation>
    </message>
    <message>
        <source>Gain set &quot;%1&quot; saved for %2.</source>
        <translation>已為 %2 儲存增益組 &quot;%1&quot;。</translation>
    </message>
    <message>
        <source>Choose a gain set to load.</source>
        <translation>請選擇要載入的增益組。</translation>
    </message>
    <message>
        <source>There is no %1 gain set &quot;%2&quot;.</source>
        <translation>沒有名為 &quot;%2&quot; 的 %1 增益組。</translation>
    </message>
    <message>
        <source>Gain set &quot;%1&quot; loaded; apply it live or use it for the next session.</source>
        <translation>已載入增益組 &quot;%1&quot;；可即時套用或用於下一療程。</translation>
    </message>
    <message>
        <source>Ignored unknown parameters: %1.</source>
        <translation>已忽略未知參數：%1。</translation>
    </message>
    <message>
        <source>&amp;Controller:</source>
        <translation>控制器(&amp;C)：</translation>
    </message>
    <message>
        <source>Controller kind</source>
        <translation>控制器類型</translation>
    </message>
    <message>
        <source>Tuning needs the engineer role: log in as an engineer to change gains.</source>
        <translation>調校需要工程師角色：請以工程師身分登入以變更增益。</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>參數</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>數值</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>單位</translation>
    </message>
    <message>
        <source>Allowed range</source>
        <translation>允許範圍</translation>
    </message>
    <message>
        <source>Live</source>
        <translation>即時</translation>
    </message>
    <message>
        <source>Controller parameters</source>
        <translation>控制器參數</translation>
    </message>
    <message>
        <source>%1 to %2</source>
        <translation>%1 至 %2</translation>
    </message>
    <message>
        <source>live</source>
        <translation>即時</translation>
    </message>
    <message>
        <source>next session</source>
        <translation>下一療程</translation>
    </message>
    <message>
        <source>Allowed: %1 %2; default %3 %2.</source>
        <translation>允許：%1 %2；預設 %3 %2。</translation>
    </message>
    <message>
        <source>Can be changed live during a session.</source>
        <translation>可在療程中即時變更。</translation>
    </message>
    <message>
        <source>Takes effect with the next session only.</source>
        <translation>僅於下一療程生效。</translation>
    </message>
    <message>
        <source>Source: %1</source>
        <translation>來源：%1</translation>
    </message>
    <message>
        <source>&amp;Apply live</source>
        <translation>即時套用(&amp;A)</translation>
    </message>
    <message>
        <source>Sends the changed live parameters to the running session; each takes effect at the next 1 ms tick and is recorded with your name and the time.</source>
        <translation>將變更的即時參數傳送至執行中的療程；每項參數於下一個 1 ms 週期生效，並記錄您的姓名與時間。</translation>
    </message>
    <message>
        <source>Apply live</source>
        <translation>即時套用</translation>
    </message>
    <message>
        <source>Use for &amp;next session</source>
        <translation>用於下一療程(&amp;N)</translation>
    </message>
    <message>
        <source>Use for next session</source>
        <translation>用於下一療程</translation>
    </message>
    <message>
        <source>The next session starts with this controller and these values; the change is recorded in the audit log.</source>
        <translation>下一療程將以此控制器與這些數值開始；變更會記錄於稽核日誌。</translation>
    </message>
    <message>
        <source>&amp;Revert</source>
        <translation>還原(&amp;R)</translation>
    </message>
    <message>
        <source>Revert</source>
        <translation>還原</translation>
    </message>
    <message>
        <source>Puts the values in effect back into the editors.</source>
        <translation>將目前生效的數值放回編輯欄。</translation>
    </message>
    <message>
        <source>&amp;Defaults</source>
        <translation>預設值(&amp;D)</translation>
    </message>
    <message>
        <source>Defaults</source>
        <translation>預設值</translation>
    </message>
    <message>
        <source>Puts the controller&apos;s default values into the editors.</source>
        <translation>將控制器的預設值填入編輯欄。</translation>
    </message>
    <message>
        <source>Gain set &amp;name:</source>
        <translation>增益組名稱(&amp;N)：</translation>
    </message>
    <message>
        <source>Gain set name</source>
        <translation>增益組名稱</translation>
    </message>
    <message>
        <source>1 to 100 characters</source>
        <translation>1 至 100 個字元</translation>
    </message>
    <message>
        <source>&amp;Save gain set</source>
        <translation>儲存增益組(&amp;S)</translation>
    </message>
    <message>
        <source>Save gain set</source>
        <translation>儲存增益組</translation>
    </message>
    <message>
        <source>Sa&amp;ved sets:</source>
        <translation>已儲存的組(&amp;V)：</translation>
    </message>
    <message>
        <source>Saved gain sets</source>
        <translation>已儲存的增益組</translation>
    </message>
    <message>
        <source>&amp;Load</source>
        <translation>載入(&amp;L)</translation>
    </message>
    <message>
        <source>Load gain set</source>
        <translation>載入增益組</translation>
    </message>
    <message>
        <source>Tuning status</source>
        <translation>調校狀態</translation>
    </message>
    <message>
        <source>Predicted margins: no identified model (Commissioning page).</source>
        <translation>預測裕度：沒有已辨識的模型（試運轉頁面）。</translation>
    </message>
    <message>
        <source>Predicted with the identified model: phase margin %1 deg, gain margin %2 dB at %3 Hz%4</source>
        <translation>依已辨識模型預測：相位裕度 %1 度，增益裕度 %2 dB，於 %3 Hz%4</translation>
    </message>
    <message>
        <source> (below %1 deg: applying asks for confirmation)</source>
        <translation>（低於 %1 度：套用時需要確認）</translation>
    </message>
</context>
<context>
    <name>softcpm::UsersPage</name>
    <message>
        <source>Therapist</source>
        <translation>治療師</translation>
    </message>
    <message>
        <source>Engineer</source>
        <translation>工程師</translation>
    </message>
    <message>
        <source>Administrator</source>
        <translation>管理員</translation>
    </message>
    <message>
        <source>Only administrators manage users. Log in as an administrator to add users, change roles or reset passwords.</source>
        <translation>僅管理員可管理使用者。請以管理員身分登入以新增使用者、變更角色或重設密碼。</translation>
    </message>
    <message>
        <source>Login</source>
        <translation>帳號</translation>
    </message>
    <message>
        <source>Full name</source>
        <translation>全名</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>角色</translation>
    </message>
    <message>
        <source>Active</source>
        <translation>啟用中</translation>
    </message>
    <message>
        <source>Users</source>
        <translation>使用者</translation>
    </message>
    <message>
        <source>Selected user</source>
        <translation>所選使用者</translation>
    </message>
    <message>
        <source>R&amp;ole:</source>
        <translation>角色(&amp;O)：</translation>
    </message>
    <message>
        <source>Role of the selected user</source>
        <translation>所選使用者的角色</translation>
    </message>
    <message>
        <source>&amp;Change role</source>
        <translation>變更角色(&amp;C)</translation>
    </message>
    <message>
        <source>Change role</source>
        <translation>變更角色</translation>
    </message>
    <message>
        <source>&amp;Deactivate</source>
        <translation>停用(&amp;D)</translation>
    </message>
    <message>
        <source>New pass&amp;word:</source>
        <translation>新密碼(&amp;W)：</translation>
    </message>
    <message>
        <source>New password of the selected user</source>
        <translation>所選使用者的新密碼</translation>
    </message>
    <message>
        <source>At least 8 characters</source>
        <translation>至少 8 個字元</translation>
    </message>
    <message>
        <source>Rep&amp;eat:</source>
        <translation>確認(&amp;E)：</translation>
    </message>
    <message>
        <source>New password again</source>
        <translation>再次輸入新密碼</translation>
    </message>
    <message>
        <source>Reset password</source>
        <translation>重設密碼</translation>
    </message>
    <message>
        <source>New user</source>
        <translation>新使用者</translation>
    </message>
    <message>
        <source>&amp;Login:</source>
        <translation>帳號(&amp;L)：</translation>
    </message>
    <message>
        <source>1 to 64 characters: letters, digits, dot, underscore, hyphen</source>
        <translation>1 至 64 個字元：字母、數字、句點、底線、連字號</translation>
    </message>
    <message>
        <source>Full &amp;name:</source>
        <translation>全名(&amp;N)：</translation>
    </message>
    <message>
        <source>Role of the new user</source>
        <translation>新使用者的角色</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>密碼(&amp;P)：</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>密碼</translation>
    </message>
    <message>
        <source>Password &amp;again:</source>
        <translation>確認密碼(&amp;A)：</translation>
    </message>
    <message>
        <source>Password again</source>
        <translation>確認密碼</translation>
    </message>
    <message>
        <source>Add user</source>
        <translation>新增使用者</translation>
    </message>
    <message>
        <source>User management message</source>
        <translation>使用者管理訊息</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source>no</source>
        <translation>否</translation>
    </message>
    <message>
        <source>Log in as an administrator to add users.</source>
        <translation>請以管理員身分登入以新增使用者。</translation>
    </message>
    <message>
        <source>Password and Password again differ: type the same password twice.</source>
        <translation>密碼與確認密碼不一致：請輸入相同的密碼兩次。</translation>
    </message>
    <message>
        <source>User %1 added.</source>
        <translation>已新增使用者 %1。</translation>
    </message>
    <message>
        <source>%1 is now: %2.</source>
        <translation>%1 的角色現在是：%2。</translation>
    </message>
    <message>
        <source>%1 deactivated: they can no longer log in.</source>
        <translation>已停用 %1：此使用者無法再登入。</translation>
    </message>
    <message>
        <source>%1 activated.</source>
        <translation>已啟用 %1。</translation>
    </message>
    <message>
        <source>New password and Repeat differ: type the same password twice.</source>
        <translation>新密碼與確認密碼不一致：請輸入相同的密碼兩次。</translation>
    </message>
    <message>
        <source>Password of %1 reset.</source>
        <translation>已重設 %1 的密碼。</translation>
    </message>
    <message>
        <source>Acti&amp;vate</source>
        <translation>啟用(&amp;V)</translation>
    </message>
    <message>
        <source>Re&amp;set password</source>
        <translation>重設密碼(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Role:</source>
        <translation>角色(&amp;R)：</translation>
    </message>
    <message>
        <source>Add &amp;user</source>
        <translation>新增使用者(&amp;U)</translation>
    </message>
    <message>
        <source>Failed sign-ins in a row (from 5 on, each attempt waits longer)</source>
        <translation>連續登入失敗（從第 5 次起，每次嘗試等候更久）</translation>
    </message>
    <message>
        <source>Failures</source>
        <translation>失敗次數</translation>
    </message>
    <message>
        <source>Last failure</source>
        <translation>最近一次失敗</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>工作站</translation>
    </message>
    <message>
        <source>Next attempt waits</source>
        <translation>下次嘗試需等候</translation>
    </message>
    <message>
        <source>Failed sign-ins</source>
        <translation>登入失敗紀錄</translation>
    </message>
    <message>
        <source>C&amp;lear failures</source>
        <translation>清除失敗紀錄(&amp;L)</translation>
    </message>
    <message>
        <source>Clear the failed sign-ins of the selected login</source>
        <translation>清除所選帳號的登入失敗紀錄</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>Select a login in the failed sign-ins list first.</source>
        <translation>請先在登入失敗清單中選擇一個帳號。</translation>
    </message>
    <message>
        <source>Failed sign-ins of %1 cleared.</source>
        <translation>已清除 %1 的登入失敗紀錄。</translation>
    </message>
</context>
<context>
    <name>softcpm::WhatIfPanel</name>
    <message>
        <source>fewer than %1 samples in the running state (%2): a session&apos;s samples.csv from softcpm-cli session, an export, or a recorded session</source>
        <translation>執行狀態中的樣本少於 %1 個（%2）：應為 softcpm-cli session 的 samples.csv、匯出檔或已記錄的療程</translation>
    </message>
    <message>
        <source>the running samples are not evenly spaced at 0.1 to 10 ms</source>
        <translation>執行狀態的樣本並非以 0.1 至 10 ms 等間隔分布</translation>
    </message>
    <message>
        <source>Recorded samples</source>
        <translation>已記錄的樣本</translation>
    </message>
    <message>
        <source>Samples (*.csv)</source>
        <translation>樣本（*.csv）</translation>
    </message>
    <message>
        <source>Choose a gain set to replay.</source>
        <translation>請選擇要重播的增益組。</translation>
    </message>
    <message>
        <source>#%1 %2, %3, %4 samples</source>
        <translation>#%1 %2，%3，%4 個樣本</translation>
    </message>
    <message>
        <source>Cannot read the sessions: %1</source>
        <translation>無法讀取療程：%1</translation>
    </message>
    <message>
        <source>Cannot read the gain sets: %1</source>
        <translation>無法讀取增益組：%1</translation>
    </message>
    <message>
        <source>Samples not loaded: %1</source>
        <translation>樣本未載入：%1</translation>
    </message>
    <message>
        <source>Samples not loaded: %1: %2</source>
        <translation>樣本未載入：%1：%2</translation>
    </message>
    <message>
        <source>No records database is open.</source>
        <translation>沒有開啟的紀錄資料庫。</translation>
    </message>
    <message>
        <source>Session #%1 not loaded: %2</source>
        <translation>療程 #%1 未載入：%2</translation>
    </message>
    <message>
        <source>session #%1</source>
        <translation>療程 #%1</translation>
    </message>
    <message>
        <source>Motion loaded; choose a candidate gain set and replay it.</source>
        <translation>已載入運動；請選擇候選增益組並重播。</translation>
    </message>
    <message>
        <source>The what-if replay needs the engineer role.</source>
        <translation>假設模擬重播需要工程師角色。</translation>
    </message>
    <message>
        <source>A replay is already running.</source>
        <translation>重播已在進行中。</translation>
    </message>
    <message>
        <source>Load a recorded session or a samples.csv first.</source>
        <translation>請先載入已記錄的療程或 samples.csv。</translation>
    </message>
    <message>
        <source>No identified model: the replay runs on the identified plant.</source>
        <translation>沒有已辨識的模型：重播是在已辨識的受控體上執行。</translation>
    </message>
    <message>
        <source>There is no %1 gain set &quot;%2&quot;.</source>
        <translation>沒有 %1 增益組「%2」。</translation>
    </message>
    <message>
        <source>Replaying %1 on the identified plant...</source>
        <translation>正在已辨識的受控體上重播 %1……</translation>
    </message>
    <message>
        <source>Replay failed: %1</source>
        <translation>重播失敗：%1</translation>
    </message>
    <message>
        <source>Replayed %1: RMS error %2 deg on the identified plant against %3 deg recorded. A replay is a simulation of the identified model, not a promise.</source>
        <translation>已重播 %1：在已辨識受控體上的 RMS 誤差為 %2 度，記錄值為 %3 度。重播是已辨識模型的模擬，並非保證。</translation>
    </message>
    <message>
        <source>Recorded &amp;session:</source>
        <translation>已記錄的療程(&amp;S)：</translation>
    </message>
    <message>
        <source>&amp;Load session</source>
        <translation>載入療程(&amp;L)</translation>
    </message>
    <message>
        <source>samples.&amp;csv...</source>
        <translation>samples.csv(&amp;C)……</translation>
    </message>
    <message>
        <source>The samples.csv of softcpm-cli session or of an export.</source>
        <translation>softcpm-cli session 或匯出檔的 samples.csv。</translation>
    </message>
    <message>
        <source>Candidate &amp;gain set:</source>
        <translation>候選增益組(&amp;G)：</translation>
    </message>
    <message>
        <source>&amp;Replay</source>
        <translation>重播(&amp;R)</translation>
    </message>
    <message>
        <source>Motion: %1, %2 s of running samples at %3 ms.</source>
        <translation>運動：%1，%2 秒的執行樣本，間隔 %3 ms。</translation>
    </message>
    <message>
        <source>No motion loaded: choose a recorded session or a samples.csv.</source>
        <translation>未載入運動：請選擇已記錄的療程或 samples.csv。</translation>
    </message>
    <message>
        <source>Angle (deg)</source>
        <translation>角度（度）</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>時間（秒）</translation>
    </message>
    <message>
        <source>What-if angles</source>
        <translation>假設模擬角度</translation>
    </message>
    <message>
        <source>reference</source>
        <translation>參考</translation>
    </message>
    <message>
        <source>recorded</source>
        <translation>已記錄</translation>
    </message>
    <message>
        <source>what-if</source>
        <translation>假設模擬</translation>
    </message>
    <message>
        <source>what-if: %1</source>
        <translation>假設模擬：%1</translation>
    </message>
    <message>
        <source>RMS error (deg)</source>
        <translation>RMS 誤差（度）</translation>
    </message>
    <message>
        <source>95 % of abs error (deg)</source>
        <translation>絕對誤差的 95 %（度）</translation>
    </message>
    <message>
        <source>Max abs error (deg)</source>
        <translation>最大絕對誤差（度）</translation>
    </message>
    <message>
        <source>Recorded</source>
        <translation>已記錄</translation>
    </message>
    <message>
        <source>What-if</source>
        <translation>假設模擬</translation>
    </message>
    <message>
        <source>What-if: %1</source>
        <translation>假設模擬：%1</translation>
    </message>
    <message>
        <source>What-if figures</source>
        <translation>假設模擬數據</translation>
    </message>
</context>
</TS>
