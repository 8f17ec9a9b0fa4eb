<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="tr_TR">
<context>
    <name>ChainColors</name>
    <message>
        <source>chain 1</source>
        <translation>zincir 1</translation>
    </message>
</context>
<context>
    <name>CsvTable</name>
    <message>
        <source>Cannot write &quot;%1&quot;: %2</source>
        <translation>&quot;%1&quot; yazılamıyor: %2</translation>
    </message>
    <message>
        <source>The sample table&apos;s columns have different lengths.</source>
        <translation>Örnek tablosunun sütunlarının uzunlukları farklı.</translation>
    </message>
    <message>
        <source>A sample has %1 parameters, the header %2.</source>
        <translation>Bir örnekte %1 parametre var, başlıkta ise %2.</translation>
    </message>
    <message>
        <source>The trajectory does not match its state and action names.</source>
        <translation>Yörünge, durum ve eylem adlarıyla uyuşmuyor.</translation>
    </message>
</context>
<context>
    <name>FigureCatalog</name>
    <message>
        <source>Normalised average return for eNAC and GPOMDP</source>
        <translation>eNAC ve GPOMDP için normalize ortalama getiri</translation>
    </message>
    <message>
        <source>Closed-loop responses for eNAC</source>
        <translation>eNAC için kapalı çevrim yanıtları</translation>
    </message>
    <message>
        <source>Closed-loop responses for GPOMDP</source>
        <translation>GPOMDP için kapalı çevrim yanıtları</translation>
    </message>
    <message>
        <source>Closed-loop responses for REINFORCE</source>
        <translation>REINFORCE için kapalı çevrim yanıtları</translation>
    </message>
    <message>
        <source>Trace plots for MCMC and gradient-based algorithms, interval reward</source>
        <translation>MCMC ve gradyan tabanlı algoritmaların iz grafikleri, aralık ödülü</translation>
    </message>
    <message>
        <source>Histograms of the MCMC policy parameters, interval reward</source>
        <translation>MCMC politika parametrelerinin histogramları, aralık ödülü</translation>
    </message>
    <message>
        <source>Convergence at equal load, interval reward</source>
        <translation>Eşit yükte yakınsama, aralık ödülü</translation>
    </message>
    <message>
        <source>A test run of each algorithm, interval reward</source>
        <translation>Her algoritmanın bir test koşusu, aralık ödülü</translation>
    </message>
    <message>
        <source>Trace plots for MCMC and gradient-based algorithms, quadratic reward</source>
        <translation>MCMC ve gradyan tabanlı algoritmaların iz grafikleri, karesel ödül</translation>
    </message>
    <message>
        <source>Histograms of the MCMC policy parameters, quadratic reward</source>
        <translation>MCMC politika parametrelerinin histogramları, karesel ödül</translation>
    </message>
    <message>
        <source>Convergence at equal load, quadratic reward</source>
        <translation>Eşit yükte yakınsama, karesel ödül</translation>
    </message>
    <message>
        <source>A test run of each algorithm, quadratic reward</source>
        <translation>Her algoritmanın bir test koşusu, karesel ödül</translation>
    </message>
    <message>
        <source>MCMC traces with N = 1, 10 and 100 particles</source>
        <translation>N = 1, 10 ve 100 parçacıkla MCMC izleri</translation>
    </message>
    <message>
        <source>MCMC return with N = 1, 10 and 100 particles</source>
        <translation>N = 1, 10 ve 100 parçacıkla MCMC getirisi</translation>
    </message>
    <message>
        <source>MCMC histograms with N = 1, 10 and 100 particles</source>
        <translation>N = 1, 10 ve 100 parçacıkla MCMC histogramları</translation>
    </message>
    <message>
        <source>MCMC with a small and a large Sigma_q, sigma = 2.5</source>
        <translation>Küçük ve büyük Sigma_q ile MCMC, sigma = 2.5</translation>
    </message>
    <message>
        <source>MCMC with a small and a large Sigma_q, sigma = 1.5</source>
        <translation>Küçük ve büyük Sigma_q ile MCMC, sigma = 1.5</translation>
    </message>
    <message>
        <source>Average return of MCMC and eNAC, 2-D manipulator</source>
        <translation>MCMC ve eNAC ortalama getirisi, 2 boyutlu manipülatör</translation>
    </message>
    <message>
        <source>Trace plots for MCMC, eNAC and adaptive PD, 2-D manipulator</source>
        <translation>MCMC, eNAC ve uyarlamalı PD iz grafikleri, 2 boyutlu manipülatör</translation>
    </message>
    <message>
        <source>Histograms of the MCMC policy parameters (last quarter), 2-D manipulator</source>
        <translation>MCMC politika parametrelerinin histogramları (son çeyrek), 2 boyutlu manipülatör</translation>
    </message>
    <message>
        <source>Tracking error in x and in y, 2-D manipulator</source>
        <translation>x ve y eksenlerinde izleme hatası, 2 boyutlu manipülatör</translation>
    </message>
    <message>
        <source>Circular reference and actual path, 2-D manipulator</source>
        <translation>Dairesel referans ve gerçek yol, 2 boyutlu manipülatör</translation>
    </message>
    <message>
        <source>Trace plots of adaptive MCMC, ballbot</source>
        <translation>Uyarlamalı MCMC iz grafikleri, ballbot</translation>
    </message>
    <message>
        <source>Histograms of adaptive MCMC, ballbot</source>
        <translation>Uyarlamalı MCMC histogramları, ballbot</translation>
    </message>
    <message>
        <source>Learned policy (theta_1, theta_2), adaptive MCMC, ballbot</source>
        <translation>Öğrenilen politika (theta_1, theta_2), uyarlamalı MCMC, ballbot</translation>
    </message>
    <message>
        <source>Learned policy (theta_3, theta_4), adaptive MCMC, ballbot</source>
        <translation>Öğrenilen politika (theta_3, theta_4), uyarlamalı MCMC, ballbot</translation>
    </message>
    <message>
        <source>Expected return of adaptive MCMC on a log scale, ballbot</source>
        <translation>Uyarlamalı MCMC beklenen getirisi, logaritmik ölçek, ballbot</translation>
    </message>
    <message>
        <source>Torque profiles of adaptive MCMC, ballbot</source>
        <translation>Uyarlamalı MCMC tork profilleri, ballbot</translation>
    </message>
    <message>
        <source>Time responses of adaptive MCMC, ballbot</source>
        <translation>Uyarlamalı MCMC zaman yanıtları, ballbot</translation>
    </message>
    <message>
        <source>Trace plots and average return, manipulator (chapter 6)</source>
        <translation>İz grafikleri ve ortalama getiri, manipülatör (6. bölüm)</translation>
    </message>
    <message>
        <source>Position error in x and in y, manipulator (chapter 6)</source>
        <translation>x ve y eksenlerinde konum hatası, manipülatör (6. bölüm)</translation>
    </message>
    <message>
        <source>Torque profiles generated by the motors (chapter 6)</source>
        <translation>Motorların ürettiği tork profilleri (6. bölüm)</translation>
    </message>
    <message>
        <source>Circular reference and actual path, manipulator (chapter 6)</source>
        <translation>Dairesel referans ve gerçek yol, manipülatör (6. bölüm)</translation>
    </message>
</context>
<context>
    <name>FigureExport</name>
    <message>
        <source>Cannot write &quot;%1&quot;: no temporary file for the table.</source>
        <translation>&quot;%1&quot; yazılamıyor: tablo için geçici dosya açılamadı.</translation>
    </message>
    <message>
        <source>Cannot write &quot;%1&quot;: the temporary table failed.</source>
        <translation>&quot;%1&quot; yazılamıyor: geçici tablo yazılamadı.</translation>
    </message>
    <message>
        <source>Cannot write &quot;%1&quot;: %2</source>
        <translation>&quot;%1&quot; yazılamıyor: %2</translation>
    </message>
    <message>
        <source>Cannot export the figure &quot;%1&quot;: its id must be a file name without a directory (&quot;fig-5.8&quot;).</source>
        <translation>&quot;%1&quot; şekli dışa aktarılamıyor: kimliği dizin içermeyen bir dosya adı olmalıdır (&quot;fig-5.8&quot;).</translation>
    </message>
    <message>
        <source>Cannot export the figure: the directory &quot;%1&quot; cannot be created.</source>
        <translation>Şekil dışa aktarılamıyor: &quot;%1&quot; dizini oluşturulamıyor.</translation>
    </message>
</context>
<context>
    <name>OptionSchema</name>
    <message>
        <source>Left proximal link</source>
        <translation>Sol proksimal uzuv</translation>
    </message>
    <message>
        <source>l1, driven by motor 1 (thesis 5.3.2: 225.14 mm).</source>
        <translation>l1, 1. motor tarafından sürülür (tez 5.3.2: 225.14 mm).</translation>
    </message>
    <message>
        <source>Right proximal link</source>
        <translation>Sağ proksimal uzuv</translation>
    </message>
    <message>
        <source>l2, driven by motor 2 (thesis 5.3.2: 225.14 mm).</source>
        <translation>l2, 2. motor tarafından sürülür (tez 5.3.2: 225.14 mm).</translation>
    </message>
    <message>
        <source>Left distal link</source>
        <translation>Sol distal uzuv</translation>
    </message>
    <message>
        <source>l3 (thesis 5.3.2: 225.14 mm).</source>
        <translation>l3 (tez 5.3.2: 225.14 mm).</translation>
    </message>
    <message>
        <source>Right distal link</source>
        <translation>Sağ distal uzuv</translation>
    </message>
    <message>
        <source>l4 (thesis 5.3.2: 225.14 mm).</source>
        <translation>l4 (tez 5.3.2: 225.14 mm).</translation>
    </message>
    <message>
        <source>Base length</source>
        <translation>Taban uzunluğu</translation>
    </message>
    <message>
        <source>Distance between the motor axes (the thesis neglects it: 0).</source>
        <translation>Motor eksenleri arasındaki uzaklık (tez bunu ihmal eder: 0).</translation>
    </message>
    <message>
        <source>Left proximal mass</source>
        <translation>Sol proksimal uzuv kütlesi</translation>
    </message>
    <message>
        <source>Uniform bar (not in the thesis: 0.10 kg).</source>
        <translation>Düzgün çubuk (tezde yok: 0.10 kg).</translation>
    </message>
    <message>
        <source>Right proximal mass</source>
        <translation>Sağ proksimal uzuv kütlesi</translation>
    </message>
    <message>
        <source>Left distal mass</source>
        <translation>Sol distal uzuv kütlesi</translation>
    </message>
    <message>
        <source>Uniform bar (not in the thesis: 0.06 kg).</source>
        <translation>Düzgün çubuk (tezde yok: 0.06 kg).</translation>
    </message>
    <message>
        <source>Right distal mass</source>
        <translation>Sağ distal uzuv kütlesi</translation>
    </message>
    <message>
        <source>End-effector mass</source>
        <translation>Uç işlevci kütlesi</translation>
    </message>
    <message>
        <source>Point mass of the handle and bearing at Q (0.02 kg).</source>
        <translation>Q noktasındaki tutamak ve yatağın noktasal kütlesi (0.02 kg).</translation>
    </message>
    <message>
        <source>Motor inertia</source>
        <translation>Motor ataleti</translation>
    </message>
    <message>
        <source>Rotor and capstan reflected to each joint (1.35e-3 kg m²).</source>
        <translation>Her ekleme yansıtılan rotor ve kabestan ataleti (1.35e-3 kg m²).</translation>
    </message>
    <message>
        <source>Joint friction</source>
        <translation>Eklem sürtünmesi</translation>
    </message>
    <message>
        <source>Viscous friction at each motor joint (0.002; the setup of 6.1 is built for low friction).</source>
        <translation>Her motor eklemindeki viskoz sürtünme (0.002; 6.1 bölümündeki düzenek düşük sürtünme için kurulmuştur).</translation>
    </message>
    <message>
        <source>Torque limit</source>
        <translation>Tork sınırı</translation>
    </message>
    <message>
        <source>Each motor&apos;s torque saturates at +-this (1 N m).</source>
        <translation>Her motorun torku ± bu değerde doyuma girer (1 N m).</translation>
    </message>
    <message>
        <source>Workspace x min</source>
        <translation>Çalışma alanı x min</translation>
    </message>
    <message>
        <source>Leaving the workspace box is a failure (eq. 5.18: -150 mm).</source>
        <translation>Çalışma alanı kutusunun dışına çıkmak başarısızlıktır (denk. 5.18: -150 mm).</translation>
    </message>
    <message>
        <source>Workspace x max</source>
        <translation>Çalışma alanı x maks</translation>
    </message>
    <message>
        <source>Eq. (5.18): 150 mm.</source>
        <translation>Denk. (5.18): 150 mm.</translation>
    </message>
    <message>
        <source>Workspace y min</source>
        <translation>Çalışma alanı y min</translation>
    </message>
    <message>
        <source>Eq. (5.18): 25 mm below cw.</source>
        <translation>Denk. (5.18): cw noktasının 25 mm altı.</translation>
    </message>
    <message>
        <source>Workspace y max</source>
        <translation>Çalışma alanı y maks</translation>
    </message>
    <message>
        <source>Eq. (5.18): 70 mm above cw.</source>
        <translation>Denk. (5.18): cw noktasının 70 mm üstü.</translation>
    </message>
    <message>
        <source>Circle centre x</source>
        <translation>Çember merkezi x</translation>
    </message>
    <message>
        <source>cw, the circle&apos;s centre (0).</source>
        <translation>cw, çemberin merkezi (0).</translation>
    </message>
    <message>
        <source>Circle centre y</source>
        <translation>Çember merkezi y</translation>
    </message>
    <message>
        <source>cw (225.14 mm, the home point).</source>
        <translation>cw (225.14 mm, ev konumu).</translation>
    </message>
    <message>
        <source>Circle radius</source>
        <translation>Çember yarıçapı</translation>
    </message>
    <message>
        <source>Thesis 5.3.2: 20 mm.</source>
        <translation>Tez 5.3.2: 20 mm.</translation>
    </message>
    <message>
        <source>Circle period</source>
        <translation>Çember periyodu</translation>
    </message>
    <message>
        <source>One revolution per 2.5 s (thesis 5.3.2).</source>
        <translation>Her 2.5 s içinde bir tur (tez 5.3.2).</translation>
    </message>
    <message>
        <source>Radius ramp</source>
        <translation>Yarıçap rampası</translation>
    </message>
    <message>
        <source>The radius grows over this time so the run starts at cw at rest (0.5 s; 0 = none).</source>
        <translation>Yarıçap bu süre boyunca büyür; böylece koşu cw noktasında durgun hâlde başlar (0.5 s; 0 = rampa yok).</translation>
    </message>
    <message>
        <source>Circle phase</source>
        <translation>Çember fazı</translation>
    </message>
    <message>
        <source>Start angle on the circle, counter-clockwise.</source>
        <translation>Çember üzerindeki başlangıç açısı, saat yönünün tersine.</translation>
    </message>
    <message>
        <source>Singularity margin</source>
        <translation>Tekillik payı</translation>
    </message>
    <message>
        <source>Failure when the five-bar&apos;s condition sine drops below this (0.1: about 5.7 deg from a singularity).</source>
        <translation>Beş çubuk mekanizmasının koşul sinüsü bu değerin altına düşerse başarısızlık sayılır (0.1: bir tekilliğe yaklaşık 5.7 derece).</translation>
    </message>
    <message>
        <source>Time step</source>
        <translation>Zaman adımı</translation>
    </message>
    <message>
        <source>Controller period: 1 kHz (thesis 5.3.3, 6.3).</source>
        <translation>Denetleyici periyodu: 1 kHz (tez 5.3.3, 6.3).</translation>
    </message>
    <message>
        <source>Model mass scale</source>
        <translation>Model kütle ölçeği</translation>
    </message>
    <message>
        <source>The computed-torque model&apos;s masses and inertias are the plant&apos;s times this (1: the exact model).</source>
        <translation>Hesaplanmış tork modelindeki kütle ve ataletler, sistemdekilerin bu katsayıyla çarpımıdır (1: tam model).</translation>
    </message>
    <message>
        <source>Model friction scale</source>
        <translation>Model sürtünme ölçeği</translation>
    </message>
    <message>
        <source>The model&apos;s friction is the plant&apos;s times this (0: no friction compensation).</source>
        <translation>Modeldeki sürtünme, sistemdekinin bu katsayıyla çarpımıdır (0: sürtünme kompanzasyonu yok).</translation>
    </message>
    <message>
        <source>Control law</source>
        <translation>Kontrol yasası</translation>
    </message>
    <message>
        <source>computed_torque: the action is a task acceleration fed through the model (chapter 6); plain_pd: the action is a task force, tau = J^T a.</source>
        <translation>computed_torque: eylem, model üzerinden uygulanan bir görev uzayı ivmesidir (6. bölüm); plain_pd: eylem bir görev uzayı kuvvetidir, tau = J^T a.</translation>
    </message>
    <message>
        <source>Exploration noise</source>
        <translation>Keşif gürültüsü</translation>
    </message>
    <message>
        <source>sigma of the Gaussian noise on the task-space command (m/s² with computed torque, N with plain PD); test runs are noise-free.</source>
        <translation>Görev uzayı komutuna eklenen Gauss gürültüsünün sigma değeri (hesaplanmış tork ile m/s², yalın PD ile N); test koşuları gürültüsüzdür.</translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>Koşu sayısı</translation>
    </message>
    <message>
        <source>Largest number of runs of Algorithm 9 (200).</source>
        <translation>Algoritma 9 için en fazla koşu sayısı (200).</translation>
    </message>
    <message>
        <source>Adaptation rate</source>
        <translation>Uyarlama oranı</translation>
    </message>
    <message>
        <source>eta of the MIT rule theta += eta e de/dtheta per time step (Alg. 9: 0.001).</source>
        <translation>Her zaman adımında uygulanan MIT kuralı theta += eta e de/dtheta içindeki eta (Alg. 9: 0.001).</translation>
    </message>
    <message>
        <source>Error unit</source>
        <translation>Hata birimi</translation>
    </message>
    <message>
        <source>The errors enter the update in this unit (1e-4 m = 0.1 mm), which sets eta&apos;s scale.</source>
        <translation>Hatalar güncellemeye bu birimde girer (1e-4 m = 0.1 mm); eta ölçeğini bu belirler.</translation>
    </message>
    <message>
        <source>Cost tolerance</source>
        <translation>Maliyet toleransı</translation>
    </message>
    <message>
        <source>Stop when J = 1/2 sum |e|^2 dt changes by less than this between runs.</source>
        <translation>J = 1/2 sum |e|^2 dt iki koşu arasında bu değerden daha az değişirse durulur.</translation>
    </message>
    <message>
        <source>Error tolerance</source>
        <translation>Hata toleransı</translation>
    </message>
    <message>
        <source>Stop when the mean |e| changes by less than this between runs.</source>
        <translation>Ortalama |e| iki koşu arasında bu değerden daha az değişirse durulur.</translation>
    </message>
    <message>
        <source>Gain floor</source>
        <translation>Kazanç alt sınırı</translation>
    </message>
    <message>
        <source>Every gain is kept &gt;= this (the projection of adaptive control).</source>
        <translation>Her kazanç &gt;= bu değerde tutulur (uyarlamalı kontroldeki izdüşüm).</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Ad</translation>
    </message>
    <message>
        <source>The experiment&apos;s name (a preset&apos;s file stem).</source>
        <translation>Deneyin adı (bir hazır ayarın uzantısız dosya adı).</translation>
    </message>
    <message>
        <source>Description</source>
        <translation>Açıklama</translation>
    </message>
    <message>
        <source>One line saying what the experiment shows.</source>
        <translation>Deneyin ne gösterdiğini anlatan tek satır.</translation>
    </message>
    <message>
        <source>Comparison groups</source>
        <translation>Karşılaştırma grupları</translation>
    </message>
    <message>
        <source>Comma-separated groups this experiment belongs to; the comparison view runs every member of a group side by side.</source>
        <translation>Bu deneyin ait olduğu, virgülle ayrılmış gruplar; karşılaştırma görünümü bir grubun tüm üyelerini yan yana çalıştırır.</translation>
    </message>
    <message>
        <source>Horizon</source>
        <translation>Ufuk</translation>
    </message>
    <message>
        <source>steps</source>
        <translation>adım</translation>
    </message>
    <message>
        <source>n, time steps per episode (thesis 5.2: n = 1000 at dt = 0.01 s).</source>
        <translation>n, epizot başına zaman adımı sayısı (tez 5.2: dt = 0.01 s için n = 1000).</translation>
    </message>
    <message>
        <source>Discount</source>
        <translation>İndirim faktörü</translation>
    </message>
    <message>
        <source>gamma in the return R = sum_t gamma^(t-1) r_t, in (0, 1] (thesis 5.2: 0.99; 5.1: 0.9).</source>
        <translation>R = sum_t gamma^(t-1) r_t getirisindeki gamma, (0, 1] aralığında (tez 5.2: 0.99; 5.1: 0.9).</translation>
    </message>
    <message>
        <source>Inverse temperature</source>
        <translation>Ters sıcaklık</translation>
    </message>
    <message>
        <source>kappa &gt; 0 of the pseudo-posterior pi(theta) ~ mu(theta) E[exp(kappa R)] (SPEC.md 2; the thesis fixes 1). A smaller kappa flattens the target so that the chain moves.</source>
        <translation>pi(theta) ~ mu(theta) E[exp(kappa R)] sözde sonsal dağılımındaki kappa &gt; 0 (SPEC.md 2; tez bunu 1 alır). Daha küçük bir kappa hedef dağılımı düzleştirir; böylece zincir hareket edebilir.</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Tohum</translation>
    </message>
    <message>
        <source>Seeds the run&apos;s random generator: same seed, same chain.</source>
        <translation>Koşunun rastgele sayı üretecini başlatır: aynı tohum, aynı zincir.</translation>
    </message>
    <message>
        <source>Plant</source>
        <translation>Sistem</translation>
    </message>
    <message>
        <source>The system to control.</source>
        <translation>Kontrol edilecek sistem.</translation>
    </message>
    <message>
        <source>Pole mass</source>
        <translation>Sarkaç kütlesi</translation>
    </message>
    <message>
        <source>m in table 5.2 (0.5 kg).</source>
        <translation>Tablo 5.2 içindeki m (0.5 kg).</translation>
    </message>
    <message>
        <source>Cart mass</source>
        <translation>Araba kütlesi</translation>
    </message>
    <message>
        <source>M in table 5.2 (0.5 kg).</source>
        <translation>Tablo 5.2 içindeki M (0.5 kg).</translation>
    </message>
    <message>
        <source>Pole length</source>
        <translation>Sarkaç uzunluğu</translation>
    </message>
    <message>
        <source>l in table 5.2: the full length of a uniform rod (0.6 m).</source>
        <translation>Tablo 5.2 içindeki l: düzgün bir çubuğun tam uzunluğu (0.6 m).</translation>
    </message>
    <message>
        <source>Cart friction</source>
        <translation>Araba sürtünmesi</translation>
    </message>
    <message>
        <source>b in table 5.2: viscous friction on the cart velocity (0.1 N s/m; SPEC.md 3.1 puts it on p_dot, where its unit belongs).</source>
        <translation>Tablo 5.2 içindeki b: araba hızına etkiyen viskoz sürtünme (0.1 N s/m; SPEC.md 3.1 bunu, biriminin de gerektirdiği gibi p_dot üzerine koyar).</translation>
    </message>
    <message>
        <source>Gravity</source>
        <translation>Yerçekimi</translation>
    </message>
    <message>
        <source>g in table 5.2 (9.81 m/s²).</source>
        <translation>Tablo 5.2 içindeki g (9.81 m/s²).</translation>
    </message>
    <message>
        <source>Sampling time of the RK4 integration, the action held over a step (thesis 5.2: 0.01 s).</source>
        <translation>RK4 integrasyonunun örnekleme zamanı; eylem bir adım boyunca sabit tutulur (tez 5.2: 0.01 s).</translation>
    </message>
    <message>
        <source>Initial angle spread</source>
        <translation>Başlangıç açısı yayılımı</translation>
    </message>
    <message>
        <source>phi_1 ~ U(-w, w) (SPEC.md 3.1: 10 deg = 0.1745 rad; the thesis says only &quot;a given random state&quot;).</source>
        <translation>phi_1 ~ U(-w, w) (SPEC.md 3.1: 10 derece = 0.1745 rad; tez yalnızca &quot;verilen rastgele bir durum&quot; der).</translation>
    </message>
    <message>
        <source>Initial position spread</source>
        <translation>Başlangıç konumu yayılımı</translation>
    </message>
    <message>
        <source>p_1 ~ U(-w, w) (SPEC.md 3.1: 0.5 m).</source>
        <translation>p_1 ~ U(-w, w) (SPEC.md 3.1: 0.5 m).</translation>
    </message>
    <message>
        <source>Initial angular-rate spread</source>
        <translation>Başlangıç açısal hız yayılımı</translation>
    </message>
    <message>
        <source>phi_dot_1 ~ U(-w, w) (0: the pole starts at rest).</source>
        <translation>phi_dot_1 ~ U(-w, w) (0: sarkaç durgun başlar).</translation>
    </message>
    <message>
        <source>Initial velocity spread</source>
        <translation>Başlangıç hızı yayılımı</translation>
    </message>
    <message>
        <source>p_dot_1 ~ U(-w, w) (0: the cart starts at rest).</source>
        <translation>p_dot_1 ~ U(-w, w) (0: araba durgun başlar).</translation>
    </message>
    <message>
        <source>State matrix of s_{t+1} = A s_t + B a_t + w_t (SPEC.md 3.4), ds x ds.</source>
        <translation>s_{t+1} = A s_t + B a_t + w_t modelinin durum matrisi (SPEC.md 3.4), ds x ds.</translation>
    </message>
    <message>
        <source>Input matrix, ds x da.</source>
        <translation>Giriş matrisi, ds x da.</translation>
    </message>
    <message>
        <source>Process-noise covariance, w_t ~ N(0, W), positive semi-definite.</source>
        <translation>Süreç gürültüsü kovaryansı, w_t ~ N(0, W), pozitif yarı tanımlı.</translation>
    </message>
    <message>
        <source>Initial mean, s_1 ~ N(m0, S0).</source>
        <translation>Başlangıç ortalaması, s_1 ~ N(m0, S0).</translation>
    </message>
    <message>
        <source>Initial covariance, positive semi-definite.</source>
        <translation>Başlangıç kovaryansı, pozitif yarı tanımlı.</translation>
    </message>
    <message>
        <source>Seconds per step, for time axes only (the model is discrete).</source>
        <translation>Adım başına saniye; yalnızca zaman eksenleri için kullanılır (model ayrık zamanlıdır).</translation>
    </message>
    <message>
        <source>Policy</source>
        <translation>Politika</translation>
    </message>
    <message>
        <source>How theta maps a state to an action.</source>
        <translation>theta parametresinin bir durumu bir eyleme nasıl eşlediği.</translation>
    </message>
    <message>
        <source>sigma, standard deviation of the Gaussian action noise, in the action&apos;s unit (N for the cart-pole; thesis 5.2: variance 4, sigma 2; test runs are noise-free).</source>
        <translation>sigma, Gauss eylem gürültüsünün standart sapması, eylemin biriminde (araba-sarkaç için N; tez 5.2: varyans 4, sigma 2; test koşuları gürültüsüzdür).</translation>
    </message>
    <message>
        <source>Error state</source>
        <translation>Hata durum değişkeni</translation>
    </message>
    <message>
        <source>The state whose negative is the error e (thesis 5.1: the pole angle).</source>
        <translation>Negatifi e hatasını veren durum değişkeni (tez 5.1: sarkaç açısı).</translation>
    </message>
    <message>
        <source>Error-rate state</source>
        <translation>Hata hızı durum değişkeni</translation>
    </message>
    <message>
        <source>The state whose negative is the error rate e_dot (thesis 5.1: phi_dot).</source>
        <translation>Negatifi e_dot hata hızını veren durum değişkeni (tez 5.1: phi_dot).</translation>
    </message>
    <message>
        <source>Error universe</source>
        <translation>Hata tanım aralığı</translation>
    </message>
    <message>
        <source>E: the error&apos;s membership functions span [-E, E], in the error state&apos;s unit (thesis 5.1: pi/2 rad).</source>
        <translation>E: hatanın üyelik fonksiyonları, hata durum değişkeninin biriminde [-E, E] aralığını kaplar (tez 5.1: pi/2 rad).</translation>
    </message>
    <message>
        <source>Error-rate universe</source>
        <translation>Hata hızı tanım aralığı</translation>
    </message>
    <message>
        <source>D: the error rate&apos;s membership functions span [-D, D] (thesis 5.1: pi/4 rad/s).</source>
        <translation>D: hata hızının üyelik fonksiyonları [-D, D] aralığını kaplar (tez 5.1: pi/4 rad/s).</translation>
    </message>
    <message>
        <source>Output singleton</source>
        <translation>Çıkış tekil değeri</translation>
    </message>
    <message>
        <source>C: the rules&apos; output singletons are -2C, -C, 0, C, 2C in the action&apos;s unit (thesis 5.1: 10, i.e. -20 ... 20 N).</source>
        <translation>C: kuralların çıkış tekil değerleri, eylemin biriminde -2C, -C, 0, C, 2C olur (tez 5.1: 10, yani -20 ... 20 N).</translation>
    </message>
    <message>
        <source>Reward</source>
        <translation>Ödül</translation>
    </message>
    <message>
        <source>The per-step reward r(s, a).</source>
        <translation>Adım başına ödül r(s, a).</translation>
    </message>
    <message>
        <source>State weight of r = -(s^T Q s + a^T C a), eq. (5.13); ds x ds, positive semi-definite (thesis 5.2: diag(12, 1.25, 2, 0.25)).</source>
        <translation>r = -(s^T Q s + a^T C a) ödülündeki durum ağırlığı, denk. (5.13); ds x ds, pozitif yarı tanımlı (tez 5.2: diag(12, 1.25, 2, 0.25)).</translation>
    </message>
    <message>
        <source>Action weight of eq. (5.13); da x da (thesis 5.2: c = 0.01).</source>
        <translation>Denk. (5.13) içindeki eylem ağırlığı; da x da (tez 5.2: c = 0.01).</translation>
    </message>
    <message>
        <source>State weights</source>
        <translation>Durum ağırlıkları</translation>
    </message>
    <message>
        <source>w of r = -(sum_i w_i |s_i| + sum_j v_j |a_j|), eq. (5.9), one per state (thesis 5.1: 3, 0.85 on phi, phi_dot).</source>
        <translation>r = -(sum_i w_i |s_i| + sum_j v_j |a_j|) ödülündeki w, denk. (5.9); her durum için bir tane (tez 5.1: phi, phi_dot için 3, 0.85).</translation>
    </message>
    <message>
        <source>Action weights</source>
        <translation>Eylem ağırlıkları</translation>
    </message>
    <message>
        <source>v of eq. (5.9), one per action (thesis 5.1: 0.1).</source>
        <translation>Denk. (5.9) içindeki v; her eylem için bir tane (tez 5.1: 0.1).</translation>
    </message>
    <message>
        <source>Allowed region</source>
        <translation>İzin verilen bölge</translation>
    </message>
    <message>
        <source>[lower, upper] per state; leave a row empty for no bound. Interval reward: 0 inside, the outside reward elsewhere (eq. 5.12: |phi| &lt;= 12 deg, |p| &lt;= 1.5 m); absolute and bounded quadratic: leaving it ends the episode with the failure reward.</source>
        <translation>Her durum için [alt, üst]; sınır istemiyorsanız satırı boş bırakın. Aralık ödülü: bölge içinde 0, başka her yerde bölge dışı ödülü (denk. 5.12: |phi| &lt;= 12 derece, |p| &lt;= 1.5 m); mutlak değer ve sınırlı karesel ödül: bölgeden çıkmak epizodu başarısızlık ödülüyle sonlandırır.</translation>
    </message>
    <message>
        <source>Reward outside</source>
        <translation>Bölge dışı ödülü</translation>
    </message>
    <message>
        <source>The interval reward outside the region, eq. (5.12): -10.</source>
        <translation>Aralık ödülünün bölge dışındaki değeri, denk. (5.12): -10.</translation>
    </message>
    <message>
        <source>Failure reward</source>
        <translation>Başarısızlık ödülü</translation>
    </message>
    <message>
        <source>Reward of the step that fails (leaves the region or the plant&apos;s limits); the episode then ends (eq. 5.18: -1e8).</source>
        <translation>Başarısız olan adımın ödülü (bölgenin ya da sistem sınırlarının dışına çıkılan adım); ardından epizot sona erer (denk. 5.18: -1e8).</translation>
    </message>
    <message>
        <source>Reward of the step that leaves the region; the episode then ends (thesis 5.1: -1000).</source>
        <translation>Bölgenin dışına çıkılan adımın ödülü; ardından epizot sona erer (tez 5.1: -1000).</translation>
    </message>
    <message>
        <source>Algorithm</source>
        <translation>Algoritma</translation>
    </message>
    <message>
        <source>How theta is searched for.</source>
        <translation>theta parametresinin nasıl arandığı.</translation>
    </message>
    <message>
        <source>Iterations</source>
        <translation>İterasyon sayısı</translation>
    </message>
    <message>
        <source>MCMC iterations of Algorithm 6, one proposal each (thesis 5.2: 50,000).</source>
        <translation>Algoritma 6 için MCMC iterasyon sayısı, her iterasyonda bir öneri (tez 5.2: 50 000).</translation>
    </message>
    <message>
        <source>Gradient steps (thesis 5.2: 500; 5.1: 200).</source>
        <translation>Gradyan adımı sayısı (tez 5.2: 500; 5.1: 200).</translation>
    </message>
    <message>
        <source>Particles</source>
        <translation>Parçacık sayısı</translation>
    </message>
    <message>
        <source>N of Algorithm 7: particles per estimate of J(theta) (thesis 5.2: 1).</source>
        <translation>Algoritma 7 içindeki N: J(theta) için yapılan her kestirimdeki parçacık sayısı (tez 5.2: 1).</translation>
    </message>
    <message>
        <source>Resampling</source>
        <translation>Yeniden örnekleme</translation>
    </message>
    <message>
        <source>The particle filter&apos;s resampling scheme (Algorithm 7: multinomial).</source>
        <translation>Parçacık filtresinin yeniden örnekleme yöntemi (Algoritma 7: multinomial).</translation>
    </message>
    <message>
        <source>ESS threshold</source>
        <translation>ESS eşiği</translation>
    </message>
    <message>
        <source>Resample when the effective sample size falls below this fraction of N; 1 resamples at every step as Algorithm 7 does.</source>
        <translation>Etkin örneklem büyüklüğü (ESS), N değerinin bu oranının altına düştüğünde yeniden örnekleme yapılır; 1 değeri, Algoritma 7 gibi her adımda yeniden örnekler.</translation>
    </message>
    <message>
        <source>Proposal covariance</source>
        <translation>Öneri kovaryansı</translation>
    </message>
    <message>
        <source>Sigma_q, random-walk proposal covariance: theta&apos; ~ N(theta, Sigma_q) (Alg. 6; thesis 5.2: diag(10, 1, 1, 1)); positive definite.</source>
        <translation>Sigma_q, rastgele yürüyüş öneri kovaryansı: theta&apos; ~ N(theta, Sigma_q) (Alg. 6; tez 5.2: diag(10, 1, 1, 1)); pozitif tanımlı.</translation>
    </message>
    <message>
        <source>Prior mean</source>
        <translation>Önsel ortalama</translation>
    </message>
    <message>
        <source>m_mu of the prior mu(theta) = N(m_mu, Sigma_mu) (thesis 5.2: 0).</source>
        <translation>mu(theta) = N(m_mu, Sigma_mu) önsel dağılımının m_mu değeri (tez 5.2: 0).</translation>
    </message>
    <message>
        <source>Prior covariance</source>
        <translation>Önsel kovaryans</translation>
    </message>
    <message>
        <source>Sigma_mu of the prior, positive definite (thesis 5.2: 1000 I).</source>
        <translation>Önsel dağılımın Sigma_mu değeri, pozitif tanımlı (tez 5.2: 1000 I).</translation>
    </message>
    <message>
        <source>Initial theta</source>
        <translation>Başlangıç theta değeri</translation>
    </message>
    <message>
        <source>theta^(0), where the chain or the gradient ascent starts.</source>
        <translation>theta^(0): zincirin ya da gradyan yükselişinin başladığı nokta.</translation>
    </message>
    <message>
        <source>Episodes per iteration</source>
        <translation>İterasyon başına epizot</translation>
    </message>
    <message>
        <source>H, episodes per gradient estimate (thesis 5.2: 100).</source>
        <translation>H, gradyan kestirimi başına epizot sayısı (tez 5.2: 100).</translation>
    </message>
    <message>
        <source>Learning rate</source>
        <translation>Öğrenme oranı</translation>
    </message>
    <message>
        <source>alpha of the fixed step theta += alpha g (Algorithms 1-3).</source>
        <translation>Sabit adımlı theta += alpha g güncellemesindeki alpha (Algoritma 1-3).</translation>
    </message>
    <message>
        <source>Normalised step</source>
        <translation>Normalize adım</translation>
    </message>
    <message>
        <source>eps of the step alpha = sqrt(eps / g^T g): theta moves sqrt(eps) per iteration whatever the gradient&apos;s scale (SPEC.md 6).</source>
        <translation>alpha = sqrt(eps / g^T g) adımındaki eps: gradyanın ölçeği ne olursa olsun theta her iterasyonda sqrt(eps) kadar ilerler (SPEC.md 6).</translation>
    </message>
    <message>
        <source>Baseline</source>
        <translation>Taban değer (baseline)</translation>
    </message>
    <message>
        <source>optimal: the per-component optimal baseline (Algorithms 1, 2); none: plain returns. eNAC ignores it.</source>
        <translation>optimal: bileşen başına optimal taban değer (Algoritma 1, 2); none: yalın getiriler. eNAC bunu dikkate almaz.</translation>
    </message>
    <message>
        <source>Cart-pole</source>
        <translation>Araba-sarkaç</translation>
    </message>
    <message>
        <source>Inverted pendulum on a cart, thesis 5.2.1 (table 5.2).</source>
        <translation>Araba üzerinde ters sarkaç, tez 5.2.1 (tablo 5.2).</translation>
    </message>
    <message>
        <source>Linear-Gaussian</source>
        <translation>Doğrusal-Gauss</translation>
    </message>
    <message>
        <source>s&apos; = A s + B a + w, where J has a closed form: the plant that proves the estimators right (SPEC.md 3.4).</source>
        <translation>s&apos; = A s + B a + w; burada J kapalı biçimde hesaplanabilir: kestiricilerin doğruluğunu kanıtlayan sistem (SPEC.md 3.4).</translation>
    </message>
    <message>
        <source>Pantograph</source>
        <translation>Pantograf</translation>
    </message>
    <message>
        <source>Planar five-bar manipulator tracking a circle, thesis 5.3.2 and chapter 6.</source>
        <translation>Bir çemberi izleyen düzlemsel beş çubuklu manipülatör, tez 5.3.2 ve 6. bölüm.</translation>
    </message>
    <message>
        <source>Linear Gaussian</source>
        <translation>Doğrusal Gauss</translation>
    </message>
    <message>
        <source>a ~ N(K s, sigma^2 I), theta = K row by row (eq. 5.11).</source>
        <translation>a ~ N(K s, sigma^2 I), theta = satır satır K (denk. 5.11).</translation>
    </message>
    <message>
        <source>Fuzzy PD</source>
        <translation>Bulanık PD</translation>
    </message>
    <message>
        <source>PD-type fuzzy controller, theta = the scaling gains (k_e, k_d), thesis 5.1.</source>
        <translation>PD tipi bulanık denetleyici, theta = ölçekleme kazançları (k_e, k_d), tez 5.1.</translation>
    </message>
    <message>
        <source>Task-space PD</source>
        <translation>Görev uzayı PD</translation>
    </message>
    <message>
        <source>Computed-torque PD on the end-effector error, theta = (kp_x, kp_y, kd_x, kd_y), thesis 5.3.</source>
        <translation>Uç işlevci hatası üzerinde hesaplanmış tork PD, theta = (kp_x, kp_y, kd_x, kd_y), tez 5.3.</translation>
    </message>
    <message>
        <source>Interval</source>
        <translation>Aralık</translation>
    </message>
    <message>
        <source>0 inside the region, a penalty outside, eq. (5.12).</source>
        <translation>Bölge içinde 0, dışında ceza, denk. (5.12).</translation>
    </message>
    <message>
        <source>Absolute value</source>
        <translation>Mutlak değer</translation>
    </message>
    <message>
        <source>Weighted absolute states and actions, eq. (5.9).</source>
        <translation>Durumların ve eylemlerin ağırlıklı mutlak değerleri, denk. (5.9).</translation>
    </message>
    <message>
        <source>Quadratic</source>
        <translation>Karesel</translation>
    </message>
    <message>
        <source>-(s^T Q s + a^T C a), eq. (5.13).</source>
        <translation>-(s^T Q s + a^T C a), denk. (5.13).</translation>
    </message>
    <message>
        <source>Bounded quadratic</source>
        <translation>Sınırlı karesel</translation>
    </message>
    <message>
        <source>Quadratic inside a box, the failure reward and the end of the episode outside, eqs. (5.18), (5.19).</source>
        <translation>Bir kutunun içinde karesel; dışında başarısızlık ödülü ve epizodun sonu, denk. (5.18), (5.19).</translation>
    </message>
    <message>
        <source>Pseudo-marginal Metropolis-Hastings with a particle filter&apos;s estimate of J (Algorithms 6, 7).</source>
        <translation>J değerinin parçacık filtresiyle kestirildiği sözde marjinal Metropolis-Hastings (Algoritma 6, 7).</translation>
    </message>
    <message>
        <source>Episodic likelihood-ratio gradient (Algorithm 1).</source>
        <translation>Epizodik olabilirlik oranı gradyanı (Algoritma 1).</translation>
    </message>
    <message>
        <source>Per-time-step likelihood-ratio gradient (Algorithm 2).</source>
        <translation>Zaman adımı başına olabilirlik oranı gradyanı (Algoritma 2).</translation>
    </message>
    <message>
        <source>Episodic natural actor-critic (Algorithm 3).</source>
        <translation>Epizodik doğal aktör-kritik (Algoritma 3).</translation>
    </message>
    <message>
        <source>Adaptive PD</source>
        <translation>Uyarlamalı PD</translation>
    </message>
    <message>
        <source>Online gradient adaptation of PD gains by the MIT rule (Algorithm 9).</source>
        <translation>PD kazançlarının MIT kuralıyla çevrim içi gradyan tabanlı uyarlanması (Algoritma 9).</translation>
    </message>
    <message>
        <source>Reference</source>
        <translation>Referans</translation>
    </message>
    <message>
        <source>The published figure the comparison shows beside the measured one: figure (what it measures), value (or note, e.g. &quot;did not converge&quot;), unit and source (e.g. thesis table 5.3).</source>
        <translation>Karşılaştırmanın ölçülen değerin yanında gösterdiği yayımlanmış değer: figure (neyi ölçtüğü), value (ya da note, örn. &quot;did not converge&quot;), unit ve source (örn. tez tablo 5.3).</translation>
    </message>
    <message>
        <source>Adaptive MCMC</source>
        <translation>Uyarlamalı MCMC</translation>
    </message>
    <message>
        <source>true: adaptive MCMC (Algorithm 8), a pre-run with the fixed Sigma_q, then Robbins-Monro adaptation of the proposal&apos;s scale and covariance (thesis 5.4); false: plain PMMH with Sigma_q throughout.</source>
        <translation>true: uyarlamalı MCMC (Algoritma 8), önce sabit Sigma_q ile bir ön koşu, ardından önerinin ölçeğinin ve kovaryansının Robbins-Monro uyarlaması (tez 5.4); false: baştan sona Sigma_q ile düz PMMH.</translation>
    </message>
    <message>
        <source>Pre-run</source>
        <translation>Ön koşu</translation>
    </message>
    <message>
        <source>Iterations with the fixed Sigma_q before the adaptation starts (thesis 5.4: 5000).</source>
        <translation>Uyarlama başlamadan önce sabit Sigma_q ile yapılan iterasyonlar (tez 5.4: 5000).</translation>
    </message>
    <message>
        <source>Target acceptance</source>
        <translation>Hedef kabul oranı</translation>
    </message>
    <message>
        <source>alpha*, the acceptance rate the scale is driven towards, in (0, 1) (Algorithm 8: 0.234).</source>
        <translation>alpha*, ölçeğin yöneltildiği kabul oranı, (0, 1) aralığında (Algoritma 8: 0.234).</translation>
    </message>
    <message>
        <source>Step-size exponent</source>
        <translation>Adım boyu üssü</translation>
    </message>
    <message>
        <source>a in the Robbins-Monro step lambda_k = (k + 1)^-a, in (0.5, 1] (Algorithm 8: 0.6); larger steps shrink faster.</source>
        <translation>Robbins-Monro adımı lambda_k = (k + 1)^-a içindeki a, (0.5, 1] aralığında (Algoritma 8: 0.6); büyük değerde adımlar daha hızlı küçülür.</translation>
    </message>
    <message>
        <source>Initial scale</source>
        <translation>Başlangıç ölçeği</translation>
    </message>
    <message>
        <source>s at the start of the adaptation; proposals are N(theta, s Sigma); &gt; 0 (default 2.38^2 / d).</source>
        <translation>Uyarlamanın başındaki s; öneriler N(theta, s Sigma); &gt; 0 (varsayılan 2.38^2 / d).</translation>
    </message>
    <message>
        <source>Covariance jitter</source>
        <translation>Kovaryans titreşimi</translation>
    </message>
    <message>
        <source>Added to Sigma&apos;s diagonal, relative to its mean diagonal, until Sigma is positive definite; in (0, 1) (default 1e-9).</source>
        <translation>Sigma pozitif tanımlı olana dek, köşegen ortalamasına göre Sigma&apos;nın köşegenine eklenir; (0, 1) aralığında (varsayılan 1e-9).</translation>
    </message>
    <message>
        <source>Freeze after</source>
        <translation>Dondurma iterasyonu</translation>
    </message>
    <message>
        <source>The last iteration that adapts, after the pre-run; from then on the proposal is fixed. 0: never freeze.</source>
        <translation>Ön koşudan sonra uyarlama yapan son iterasyon; ondan sonra öneri sabittir. 0: hiç dondurma.</translation>
    </message>
    <message>
        <source>Ball radius</source>
        <translation>Top yarıçapı</translation>
    </message>
    <message>
        <source>r_K of the ETH Rezero (SPEC.md 3.3: 0.125 m).</source>
        <translation>ETH Rezero&apos;nun r_K değeri (SPEC.md 3.3: 0.125 m).</translation>
    </message>
    <message>
        <source>Ball mass</source>
        <translation>Top kütlesi</translation>
    </message>
    <message>
        <source>m_K (SPEC.md 3.3: 2.29 kg).</source>
        <translation>m_K (SPEC.md 3.3: 2.29 kg).</translation>
    </message>
    <message>
        <source>Ball inertia</source>
        <translation>Top eylemsizliği</translation>
    </message>
    <message>
        <source>Theta_K about the ball&apos;s centre (SPEC.md 3.3: 0.0239 kg m²).</source>
        <translation>Topun merkezine göre Theta_K (SPEC.md 3.3: 0.0239 kg m²).</translation>
    </message>
    <message>
        <source>Omniwheel radius</source>
        <translation>Çok yönlü tekerlek yarıçapı</translation>
    </message>
    <message>
        <source>r_W (SPEC.md 3.3: 0.06 m).</source>
        <translation>r_W (SPEC.md 3.3: 0.06 m).</translation>
    </message>
    <message>
        <source>Omniwheel inertia</source>
        <translation>Çok yönlü tekerlek eylemsizliği</translation>
    </message>
    <message>
        <source>Theta_W of one omniwheel with its motor, about its axle (SPEC.md 3.3: 0.00315 kg m²).</source>
        <translation>Bir çok yönlü tekerleğin motoruyla birlikte, miline göre Theta_W değeri (SPEC.md 3.3: 0.00315 kg m²).</translation>
    </message>
    <message>
        <source>Body mass</source>
        <translation>Gövde kütlesi</translation>
    </message>
    <message>
        <source>m_AW, the body with the wheels&apos; masses (SPEC.md 3.3: 12.2 kg).</source>
        <translation>m_AW, tekerleklerin kütleleriyle birlikte gövde (SPEC.md 3.3: 12.2 kg).</translation>
    </message>
    <message>
        <source>Body centre-of-mass height</source>
        <translation>Gövde kütle merkezi yüksekliği</translation>
    </message>
    <message>
        <source>l, the body&apos;s centre of mass above the ball centre (SPEC.md 3.3: 0.339 m).</source>
        <translation>l, gövdenin kütle merkezinin top merkezinden yüksekliği (SPEC.md 3.3: 0.339 m).</translation>
    </message>
    <message>
        <source>Body inertia x</source>
        <translation>Gövde eylemsizliği x</translation>
    </message>
    <message>
        <source>Theta_x about the ball centre, body axes (SPEC.md 3.3: 2.026 kg m²).</source>
        <translation>Top merkezine göre Theta_x, gövde eksenlerinde (SPEC.md 3.3: 2.026 kg m²).</translation>
    </message>
    <message>
        <source>Body inertia y</source>
        <translation>Gövde eylemsizliği y</translation>
    </message>
    <message>
        <source>Theta_y about the ball centre (SPEC.md 3.3: 2.025 kg m²).</source>
        <translation>Top merkezine göre Theta_y (SPEC.md 3.3: 2.025 kg m²).</translation>
    </message>
    <message>
        <source>Body inertia z</source>
        <translation>Gövde eylemsizliği z</translation>
    </message>
    <message>
        <source>Theta_z, the yaw inertia (SPEC.md 3.3: 0.092 kg m²).</source>
        <translation>Theta_z, sapma eylemsizliği (SPEC.md 3.3: 0.092 kg m²).</translation>
    </message>
    <message>
        <source>Wheel zenith angle</source>
        <translation>Tekerlek zenit açısı</translation>
    </message>
    <message>
        <source>alpha, the omniwheels&apos; contact points from the ball&apos;s top (SPEC.md 3.3: 45 deg = 0.7854 rad).</source>
        <translation>alpha, çok yönlü tekerleklerin temas noktalarının topun tepesinden açısı (SPEC.md 3.3: 45 derece = 0.7854 rad).</translation>
    </message>
    <message>
        <source>g (9.81 m/s²).</source>
        <translation>g (9.81 m/s²).</translation>
    </message>
    <message>
        <source>Sampling time of the RK4 integration, the torques held over a step (thesis 5.4: 0.01 s).</source>
        <translation>RK4 integrasyonunun örnekleme süresi; torklar bir adım boyunca sabit tutulur (tez 5.4: 0.01 s).</translation>
    </message>
    <message>
        <source>Tilt limit</source>
        <translation>Eğim sınırı</translation>
    </message>
    <message>
        <source>|phi_x| or |phi_y| beyond this is a failure (thesis eq. 5.19: 20 deg = 0.349 rad).</source>
        <translation>|phi_x| veya |phi_y| bunu aşarsa başarısızlıktır (tez denk. 5.19: 20 derece = 0.349 rad).</translation>
    </message>
    <message>
        <source>Initial roll</source>
        <translation>Başlangıç yuvarlanması</translation>
    </message>
    <message>
        <source>The centre of phi_x&apos;s initial distribution (0: upright).</source>
        <translation>phi_x&apos;in başlangıç dağılımının merkezi (0: dik).</translation>
    </message>
    <message>
        <source>Initial pitch</source>
        <translation>Başlangıç yunuslaması</translation>
    </message>
    <message>
        <source>The centre of phi_y&apos;s initial distribution (0: upright).</source>
        <translation>phi_y&apos;nin başlangıç dağılımının merkezi (0: dik).</translation>
    </message>
    <message>
        <source>Initial tilt spread</source>
        <translation>Başlangıç eğimi yayılımı</translation>
    </message>
    <message>
        <source>phi_x, phi_y ~ U(-w, w) at the start of an episode (5 deg = 0.0873 rad), the body at rest.</source>
        <translation>Bölüm başında phi_x, phi_y ~ U(-w, w) (5 derece = 0.0873 rad), gövde durgun.</translation>
    </message>
    <message>
        <source>Initial yaw spread</source>
        <translation>Başlangıç sapması yayılımı</translation>
    </message>
    <message>
        <source>phi_z ~ U(-w, w) (0: the body starts facing x).</source>
        <translation>phi_z ~ U(-w, w) (0: gövde x yönüne bakarak başlar).</translation>
    </message>
    <message>
        <source>Ballbot</source>
        <translation>Top robot (ballbot)</translation>
    </message>
    <message>
        <source>A body balancing on a ball driven by three omniwheels, 3D, thesis 5.4 (ETH Rezero parameters, SPEC.md 3.3).</source>
        <translation>Üç çok yönlü tekerlekle sürülen bir topun üzerinde dengede duran gövde, 3B, tez 5.4 (ETH Rezero parametreleri, SPEC.md 3.3).</translation>
    </message>
    <message>
        <source>Chains</source>
        <translation>Zincirler</translation>
    </message>
    <message>
        <source>Independent chains run in parallel, each with its own random numbers; chains after the first start at a draw from the prior (the thesis: 1).</source>
        <translation>Paralel koşan bağımsız zincirler, her biri kendi rastgele sayılarıyla; ilkinden sonraki zincirler önsel dağılımdan bir çekilişle başlar (tez: 1).</translation>
    </message>
    <message>
        <source>Noise correlation (rho)</source>
        <translation>Gürültü korelasyonu (rho)</translation>
    </message>
    <message>
        <source>Correlated pseudo-marginal MH: the estimator&apos;s random numbers move with theta, u&apos; = rho u + sqrt(1 - rho^2) eps, so estimates at nearby gains agree and far more proposals are accepted (try 0.99). 0 is ordinary PMMH.</source>
        <translation>Korelasyonlu sözde-marjinal MH: kestiricinin rastgele sayıları theta ile birlikte hareket eder, u&apos; = rho u + sqrt(1 - rho^2) eps; böylece yakın kazançlardaki kestirimler birbirine uyar ve çok daha fazla öneri kabul edilir (0.99 deneyin). 0 sıradan PMMH&apos;dir.</translation>
    </message>
    <message>
        <source>Population</source>
        <translation>Popülasyon</translation>
    </message>
    <message>
        <source>M theta-particles carried from the prior to the posterior (&gt;= 2; default 500).</source>
        <translation>Öncülden sonsala taşınan M theta-parçacığı (&gt;= 2; varsayılan 500).</translation>
    </message>
    <message>
        <source>N of Algorithm 7: particles per estimate of J(theta) for each theta-particle (thesis 5.2: 1).</source>
        <translation>Algoritma 7&apos;nin N&apos;si: her theta-parçacığı için J(theta) kestirimi başına parçacık sayısı (tez 5.2: 1).</translation>
    </message>
    <message>
        <source>The particle filter resamples when its effective sample size falls below this fraction of N; 1 resamples at every step.</source>
        <translation>Parçacık filtresi, etkin örneklem büyüklüğü N&apos;nin bu kesrinin altına düştüğünde yeniden örnekler; 1 her adımda yeniden örnekler.</translation>
    </message>
    <message>
        <source>Target ESS</source>
        <translation>Hedef ESS</translation>
    </message>
    <message>
        <source>The fraction of M each stage&apos;s reweighting keeps as effective sample size, in (0, 1); the next temperature is found by bisection (default 0.5).</source>
        <translation>Her aşamanın yeniden ağırlıklandırmasının etkin örneklem büyüklüğü olarak koruduğu M kesri, (0, 1) aralığında; sonraki sıcaklık ikiye bölmeyle bulunur (varsayılan 0.5).</translation>
    </message>
    <message>
        <source>Fixed schedule</source>
        <translation>Sabit çizelge</translation>
    </message>
    <message>
        <source>Optional fixed temperatures beta_1 &lt; ... &lt; beta_S, the last equal to the final beta; empty: adaptive temperatures.</source>
        <translation>İsteğe bağlı sabit sıcaklıklar beta_1 &lt; ... &lt; beta_S, sonuncusu son betaya eşit; boş: uyarlamalı sıcaklıklar.</translation>
    </message>
    <message>
        <source>Final beta</source>
        <translation>Son beta</translation>
    </message>
    <message>
        <source>The last temperature, in (0, 1]; 1 (default) targets the posterior mu(theta) J(theta), so kappa keeps its meaning.</source>
        <translation>Son sıcaklık, (0, 1] aralığında; 1 (varsayılan) sonsal mu(theta) J(theta)&apos;yı hedefler, böylece kappa anlamını korur.</translation>
    </message>
    <message>
        <source>Moves per stage</source>
        <translation>Aşama başına hamle</translation>
    </message>
    <message>
        <source>K pseudo-marginal MH moves of every particle at every stage (default 5).</source>
        <translation>Her aşamada her parçacığın K sözde-marjinal MH hamlesi (varsayılan 5).</translation>
    </message>
    <message>
        <source>Proposal scale</source>
        <translation>Öneri ölçeği</translation>
    </message>
    <message>
        <source>c of the moves&apos; random walk N(theta, c^2 Sigma), Sigma the population&apos;s covariance; 0 (default) means 2.38 / sqrt(d).</source>
        <translation>Hamlelerin rastgele yürüyüşü N(theta, c^2 Sigma)&apos;nın c&apos;si, Sigma popülasyonun kovaryansı; 0 (varsayılan) 2.38 / sqrt(d) demektir.</translation>
    </message>
    <message>
        <source>Correlated moves: each particle&apos;s estimator noise moves with it, u&apos; = rho u + sqrt(1 - rho^2) eps (try 0.99); 0 draws fresh noise. Needs a simulated plant.</source>
        <translation>İlişkili hamleler: her parçacığın kestirici gürültüsü onunla birlikte hareket eder, u&apos; = rho u + sqrt(1 - rho^2) eps (0.99 deneyin); 0 yeni gürültü çeker. Benzetimli bir sistem gerektirir.</translation>
    </message>
    <message>
        <source>Stages at most</source>
        <translation>En çok aşama</translation>
    </message>
    <message>
        <source>The run stops after this many stages even before the final beta (default 100); an adaptive run usually ends much earlier.</source>
        <translation>Koşu, son betaya ulaşmadan da bu kadar aşamadan sonra durur (varsayılan 100); uyarlamalı bir koşu genellikle çok daha önce biter.</translation>
    </message>
    <message>
        <source>m_mu of the prior mu(theta) = N(m_mu, Sigma_mu) the population is drawn from (thesis 5.2: 0).</source>
        <translation>Popülasyonun çekildiği öncül mu(theta) = N(m_mu, Sigma_mu)&apos;nun m_mu&apos;su (tez 5.2: 0).</translation>
    </message>
    <message>
        <source>Tempered SMC</source>
        <translation>Tavlanmış SMC</translation>
    </message>
    <message>
        <source>A population of gains carried from the prior to the posterior through tempered targets mu J^beta, with pseudo-marginal moves and the marginal likelihood on the way.</source>
        <translation>Kazançlardan oluşan bir popülasyon, tavlanmış hedefler mu J^beta üzerinden öncülden sonsala taşınır; sözde-marjinal hamlelerle ve yol boyunca marjinal olabilirlikle.</translation>
    </message>
</context>
<context>
    <name>PlotExport</name>
    <message>
        <source>Exported by the Bayesian policy search workbench</source>
        <translation>Bayesçi politika arama çalışma ortamı tarafından dışa aktarıldı</translation>
    </message>
    <message>
        <source>There is no plot to export.</source>
        <translation>Dışa aktarılacak grafik yok.</translation>
    </message>
    <message>
        <source>Cannot export to &quot;%1&quot;: the file name must end in .png, .svg or .pdf.</source>
        <translation>&quot;%1&quot; dosyasına dışa aktarılamıyor: dosya adı .png, .svg ya da .pdf ile bitmelidir.</translation>
    </message>
    <message>
        <source>Cannot write &quot;%1&quot;: %2</source>
        <translation>&quot;%1&quot; yazılamıyor: %2</translation>
    </message>
    <message>
        <source>Rendering the plot to &quot;%1&quot; failed.</source>
        <translation>Grafiğin &quot;%1&quot; dosyasına çizilmesi başarısız oldu.</translation>
    </message>
    <message>
        <source>Cannot export to &quot;%1&quot;: the PNG scale %2 is not in (0, %3].</source>
        <translation>&quot;%1&quot; dosyasına dışa aktarılamıyor: PNG ölçeği %2, (0, %3] aralığında değil.</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 min %2 s</source>
        <translation>%1 dk %2 s</translation>
    </message>
    <message>
        <source>%1 h %2 min</source>
        <translation>%1 sa %2 dk</translation>
    </message>
    <message>
        <source>cannot create the folder %1</source>
        <translation>%1 klasörü oluşturulamıyor</translation>
    </message>
    <message>
        <source>cannot write %1</source>
        <translation>%1 yazılamıyor</translation>
    </message>
</context>
<context>
    <name>RunObjective</name>
    <message>
        <source>Mean tracking error of the run</source>
        <translation>Koşunun ortalama izleme hatası</translation>
    </message>
    <message>
        <source>mean |e| [mm]</source>
        <translation>ortalama |e| [mm]</translation>
    </message>
    <message>
        <source>run</source>
        <translation>koşu</translation>
    </message>
    <message>
        <source>Average return of the batch</source>
        <translation>Yığının ortalama getirisi</translation>
    </message>
    <message>
        <source>average return R</source>
        <translation>ortalama getiri R</translation>
    </message>
    <message>
        <source>iteration</source>
        <translation>iterasyon</translation>
    </message>
    <message>
        <source>log Ĵ of the chain&apos;s state</source>
        <translation>Zincirin mevcut durumunun log Ĵ değeri</translation>
    </message>
    <message>
        <source>log Ĵ</source>
        <translation>log Ĵ</translation>
    </message>
    <message>
        <source>log Ĵ of the population&apos;s particles</source>
        <translation>popülasyonun parçacıklarının log Ĵ değeri</translation>
    </message>
    <message>
        <source>stage × population + particle</source>
        <translation>aşama × popülasyon + parçacık</translation>
    </message>
</context>
<context>
    <name>WorkbenchOptions</name>
    <message>
        <source>Bayesian policy search workbench: learn controller gains by MCMC.</source>
        <translation>Bayesçi politika arama çalışma ortamı: denetleyici kazançlarını MCMC ile öğrenin.</translation>
    </message>
    <message>
        <source>Open the preset &lt;name&gt;.</source>
        <translation>&lt;name&gt; hazır ayarını aç.</translation>
    </message>
    <message>
        <source>Run &lt;k&gt; iterations instead of the preset&apos;s.</source>
        <translation>Hazır ayardaki iterasyon sayısı yerine &lt;k&gt; iterasyon çalıştır.</translation>
    </message>
    <message>
        <source>When the run ends, write all plots and CSV files to &lt;dir&gt;.</source>
        <translation>Koşu bitince tüm grafikleri ve CSV dosyalarını &lt;dir&gt; klasörüne yaz.</translation>
    </message>
    <message>
        <source>Start the run at once.</source>
        <translation>Koşuyu hemen başlat.</translation>
    </message>
    <message>
        <source>Exit when the run (and export) is done.</source>
        <translation>Koşu (ve dışa aktarma) bitince çık.</translation>
    </message>
    <message>
        <source>Measure event-loop latency, plot refresh rate and run speed, print them and exit.</source>
        <translation>Olay döngüsü gecikmesini, grafik yenileme hızını ve koşu hızını ölç, yazdır ve çık.</translation>
    </message>
    <message>
        <source>User-interface language (en, tr).</source>
        <translation>Kullanıcı arayüzü dili (en, tr).</translation>
    </message>
    <message>
        <source>An experiment file to open.</source>
        <translation>Açılacak bir deney dosyası.</translation>
    </message>
    <message>
        <source>--preset: unknown preset &apos;%1&apos; (bps presets lists them)</source>
        <translation>--preset: bilinmeyen hazır ayar &apos;%1&apos; (liste için: bps presets)</translation>
    </message>
    <message>
        <source>expected at most one file, got %1</source>
        <translation>en fazla bir dosya bekleniyordu, %1 verildi</translation>
    </message>
    <message>
        <source>give either --preset or a file, not both</source>
        <translation>ya --preset ya da bir dosya verin, ikisini birden değil</translation>
    </message>
    <message>
        <source>--iterations: expected an integer &gt;= 1, got &apos;%1&apos;</source>
        <translation>--iterations: 1 veya daha büyük bir tamsayı bekleniyordu, &apos;%1&apos; verildi</translation>
    </message>
    <message>
        <source>--language: expected en or tr, got &apos;%1&apos;</source>
        <translation>--language: en ya da tr bekleniyordu, &apos;%1&apos; verildi</translation>
    </message>
    <message>
        <source>Open the Compare window on the preset group &lt;group&gt; and start.</source>
        <translation>Karşılaştırma penceresini &lt;group&gt; hazır ayar grubuyla aç ve başlat.</translation>
    </message>
    <message>
        <source>--view: expected one of %1, got &apos;%2&apos;</source>
        <translation>--view: %1 değerlerinden biri bekleniyordu, &apos;%2&apos; verildi</translation>
    </message>
    <message>
        <source>--compare: unknown group &apos;%1&apos; (bps compare --list)</source>
        <translation>--compare: bilinmeyen grup &apos;%1&apos; (bps compare --list)</translation>
    </message>
    <message>
        <source>--runs: expected an integer from 1 to 100, got &apos;%1&apos;</source>
        <translation>--runs: 1 ile 100 arasında bir tamsayı bekleniyordu, &apos;%1&apos; verildi</translation>
    </message>
    <message>
        <source>Connect the Hardware dock to &lt;link&gt; (udp://HOST:PORT or serial:PATH?baud=B).</source>
        <translation>Donanım panelini &lt;link&gt; bağlantısına bağla (udp://HOST:PORT veya serial:PATH?baud=B).</translation>
    </message>
    <message>
        <source>Measure the emergency stop from the key press to the device&apos;s acknowledged zero torque against the emulator, print and exit.</source>
        <translation>Acil durdurmayı, tuşa basılmasından cihazın sıfır torku onaylamasına kadar emülatöre karşı ölç, yazdır ve çık.</translation>
    </message>
    <message>
        <source>E-stop presses for --estop-benchmark.</source>
        <translation>--estop-benchmark için acil durdurma basışı sayısı.</translation>
    </message>
    <message>
        <source>The bps-pantograph-emulator to start for --estop-benchmark.</source>
        <translation>--estop-benchmark için başlatılacak bps-pantograph-emulator.</translation>
    </message>
    <message>
        <source>After --estop-benchmark, keep the window open.</source>
        <translation>--estop-benchmark bittikten sonra pencereyi açık tut.</translation>
    </message>
    <message>
        <source>--link: %1</source>
        <translation>--link: %1</translation>
    </message>
    <message>
        <source>--trials: expected an integer from 1 to 1000, got &apos;%1&apos;</source>
        <translation>--trials: 1 ile 1000 arasında bir tamsayı bekleniyordu, &apos;%1&apos; verildi</translation>
    </message>
    <message>
        <source>With --link: once connected, tune the experiment on the device, checkpointed into &lt;dir&gt; (resumed if &lt;dir&gt; holds a checkpoint).</source>
        <translation>--link ile: bağlanınca deneyi cihazda ayarla, kontrol noktası &lt;dir&gt; içine yazılır (&lt;dir&gt; bir kontrol noktası içeriyorsa sürdürülür).</translation>
    </message>
    <message>
        <source>--tune needs --link</source>
        <translation>--tune için --link gerekir</translation>
    </message>
    <message>
        <source>Runs per algorithm for --compare and --figure.</source>
        <translation>--compare ve --figure için algoritma başına koşu sayısı.</translation>
    </message>
    <message>
        <source>Make the thesis figure &lt;id&gt; (fig-5.8, 5.8, a list 5.8,5.9 or all) headless and write ID.png, .svg, .pdf and .csv to the --export folder; without --export, open the Figures window on one figure and make it.</source>
        <translation>Tez şekli &lt;id&gt; (fig-5.8, 5.8, 5.8,5.9 gibi bir liste ya da all) arayüzsüz üretilir ve ID.png, .svg, .pdf ve .csv --export klasörüne yazılır; --export olmadan Şekiller penceresi tek bir şekilde açılır ve şekil üretilir.</translation>
    </message>
    <message>
        <source>For --figure: run this fraction &lt;f&gt; in (0, 1] of every preset&apos;s iterations (equal load kept).</source>
        <translation>--figure için: her hazır ayarın yinelemelerinin (0, 1] aralığındaki &lt;f&gt; kesri koşulur (eşit yük korunur).</translation>
    </message>
    <message>
        <source>For --figure: the PNG&apos;s size as a multiple &lt;s&gt; in (0, 8] of the figure&apos;s base size.</source>
        <translation>--figure için: PNG boyutu, şeklin temel boyutunun (0, 8] aralığındaki &lt;s&gt; katı.</translation>
    </message>
    <message>
        <source>Print the thesis figures that can be made, and those that cannot with why, and exit.</source>
        <translation>Üretilebilen tez şekillerini ve üretilemeyenleri nedenleriyle yazdır ve çık.</translation>
    </message>
    <message>
        <source>With --list-figures: print README&apos;s gallery section.</source>
        <translation>--list-figures ile: README&apos;nin galeri bölümünü yazdır.</translation>
    </message>
    <message>
        <source>--figure: unknown figure &apos;%1&apos; (--list-figures lists them)</source>
        <translation>--figure: bilinmeyen şekil &apos;%1&apos; (--list-figures hepsini listeler)</translation>
    </message>
    <message>
        <source>--figure: expected a figure id, got &apos;%1&apos;</source>
        <translation>--figure: bir şekil kimliği bekleniyordu, &apos;%1&apos; verildi</translation>
    </message>
    <message>
        <source>--figure with several figures needs --export DIR (where the files go)</source>
        <translation>--figure birden çok şekille --export DIR ister (dosyaların yazılacağı yer)</translation>
    </message>
    <message>
        <source>--fraction: expected a number in (0, 1], got &apos;%1&apos;</source>
        <translation>--fraction: (0, 1] aralığında bir sayı bekleniyordu, &apos;%1&apos; verildi</translation>
    </message>
    <message>
        <source>--png-scale: expected a number in (0, 8], got &apos;%1&apos;</source>
        <translation>--png-scale: (0, 8] aralığında bir sayı bekleniyordu, &apos;%1&apos; verildi</translation>
    </message>
    <message>
        <source>--fraction and --png-scale need --figure</source>
        <translation>--fraction ve --png-scale, --figure ister</translation>
    </message>
    <message>
        <source>--markdown needs --list-figures</source>
        <translation>--markdown, --list-figures ister</translation>
    </message>
    <message>
        <source>give either --figure or --list-figures, not both</source>
        <translation>ya --figure ya da --list-figures verin, ikisini birden değil</translation>
    </message>
    <message>
        <source>Show the results tab &lt;name&gt; (traces, histograms, return, acceptance, adaptation, time, path, animation, diagnostics, autocorrelation, stages).</source>
        <translation>Sonuçlar sekmesi &lt;name&gt; gösterilir (traces, histograms, return, acceptance, adaptation, time, path, animation, diagnostics, autocorrelation, stages).</translation>
    </message>
</context>
<context>
    <name>bps::widgets::AcceptancePlot</name>
    <message numerus="yes">
        <source>last %n proposals</source>
        <translation>
            <numerusform>son %n öneri</numerusform>
        </translation>
    </message>
    <message>
        <source>cumulative</source>
        <translation>birikimli</translation>
    </message>
    <message>
        <source>Acceptance rate</source>
        <translation>Kabul oranı</translation>
    </message>
    <message>
        <source>iteration</source>
        <translation>iterasyon</translation>
    </message>
    <message>
        <source>acceptance rate</source>
        <translation>kabul oranı</translation>
    </message>
</context>
<context>
    <name>bps::widgets::AdaptationPlot</name>
    <message>
        <source>proposal scale s (right, log)</source>
        <translation>öneri ölçeği s (sağ, log)</translation>
    </message>
    <message>
        <source>proposal scale s</source>
        <translation>öneri ölçeği s</translation>
    </message>
    <message>
        <source>iteration</source>
        <translation>iterasyon</translation>
    </message>
    <message>
        <source>acceptance rate</source>
        <translation>kabul oranı</translation>
    </message>
    <message numerus="yes">
        <source>acceptance, last %n proposals</source>
        <translation>
            <numerusform>kabul, son %n öneri</numerusform>
        </translation>
    </message>
    <message>
        <source>Acceptance and proposal scale</source>
        <translation>Kabul oranı ve öneri ölçeği</translation>
    </message>
    <message>
        <source>Acceptance in a window growing with the run (fixed proposal: no scale)</source>
        <translation>Koşuyla büyüyen bir penceredeki kabul oranı (sabit öneri: ölçek yok)</translation>
    </message>
    <message>
        <source>target %1</source>
        <translation>hedef %1</translation>
    </message>
    <message>
        <source>end of pre-run (%1)</source>
        <translation>ön koşunun sonu (%1)</translation>
    </message>
</context>
<context>
    <name>bps::widgets::AnimationView</name>
    <message>
        <source>%1x</source>
        <translation>%1x</translation>
    </message>
    <message>
        <source>Playback speed relative to real time</source>
        <translation>Gerçek zamana göre oynatma hızı</translation>
    </message>
    <message>
        <source>Drag to move through the test run</source>
        <translation>Test koşusunda ilerlemek için sürükleyin</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>Hız:</translation>
    </message>
    <message>
        <source>%1 / %2 s</source>
        <translation>%1 / %2 s</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Duraklat</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>Oynat</translation>
    </message>
    <message>
        <source>Pause the animation</source>
        <translation>Animasyonu duraklat</translation>
    </message>
    <message>
        <source>Play the test run, looping at the end</source>
        <translation>Test koşusunu oynat; sona gelince başa döner</translation>
    </message>
    <message>
        <source>No drawing for this plant.</source>
        <translation>Bu sistem için çizim yok.</translation>
    </message>
    <message>
        <source>This run failed at step %1 (t = %2 s).</source>
        <translation>Bu koşu %1. adımda başarısız oldu (t = %2 s).</translation>
    </message>
    <message>
        <source>No drawing for this plant</source>
        <translation>Bu sistem için çizim yok</translation>
    </message>
    <message>
        <source>No test run to show yet</source>
        <translation>Henüz gösterilecek test koşusu yok</translation>
    </message>
</context>
<context>
    <name>bps::widgets::AutocorrelationPlot</name>
    <message>
        <source>lag [iterations]</source>
        <translation>gecikme [iterasyon]</translation>
    </message>
    <message>
        <source>autocorrelation</source>
        <translation>otokorelasyon</translation>
    </message>
</context>
<context>
    <name>bps::widgets::BallbotDrawing</name>
    <message>
        <source>The run diverged here: the state is not finite.</source>
        <translation>Koşu burada ıraksadı: durum sonlu değil.</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>side view (x–z)
φy = %1°   ball x = %2 m</source>
        <translation>yandan görünüş (x–z)
φy = %1°   top x = %2 m</translation>
    </message>
    <message>
        <source>%1° fails</source>
        <translation>%1° başarısız</translation>
    </message>
    <message>
        <source>top view (x–y)
φx = %1°   φz = %2°   tilt %3°</source>
        <translation>üstten görünüş (x–y)
φx = %1°   φz = %2°   eğim %3°</translation>
    </message>
    <message>
        <source>τ%1</source>
        <translation>τ%1</translation>
    </message>
    <message>
        <source>%1 N m</source>
        <translation>%1 N m</translation>
    </message>
    <message>
        <source>Ballbot: side view (x–z) with the body (blue, COM dot at %1 m) and the ball (orange, r = %2 m) to scale, tilt from the dashed vertical; top view: the lean arrow (its length the tilt, the dashed ring %3°), wheels 1–3 turned by the yaw, the ball&apos;s track; bars: motor torques (full bar = %4 N m).</source>
        <translation>Top robot: ölçekli yandan görünüş (x–z), gövde (mavi, kütle merkezi noktası %1 m) ve top (turuncu, r = %2 m), eğim kesikli düşeyden; üstten görünüş: eğilme oku (uzunluğu eğim, kesikli halka %3°), sapmayla dönen 1–3 numaralı tekerlekler, topun izi; çubuklar: motor torkları (tam çubuk = %4 N m).</translation>
    </message>
</context>
<context>
    <name>bps::widgets::BoxEditor</name>
    <message>
        <source>lower</source>
        <translation>alt</translation>
    </message>
    <message>
        <source>upper</source>
        <translation>üst</translation>
    </message>
    <message>
        <source>%1: give both bounds as numbers or leave both empty, got &apos;%2&apos;</source>
        <translation>%1: iki sınırı da sayı olarak girin ya da ikisini de boş bırakın; girilen: &apos;%2&apos;</translation>
    </message>
</context>
<context>
    <name>bps::widgets::CartPoleDrawing</name>
    <message>
        <source>The run diverged here: the state is not finite.</source>
        <translation>Koşu burada ıraksadı: durum sonlu değil.</translation>
    </message>
    <message>
        <source>limit %1 m</source>
        <translation>sınır %1 m</translation>
    </message>
    <message>
        <source>φ = %1°    p = %2 m    a = %3 N</source>
        <translation>φ = %1°    p = %2 m    a = %3 N</translation>
    </message>
    <message>
        <source>Cart-pole: pole %1 m drawn to scale, angle φ from upright; red posts: track limits; green arrow: force on the cart (longest = %2 N).</source>
        <translation>Araba-sarkaç: sarkaç (%1 m) ölçekli çizilmiştir, φ açısı dik konumdan ölçülür; kırmızı direkler: ray sınırları; yeşil ok: arabaya uygulanan kuvvet (en uzun = %2 N).</translation>
    </message>
</context>
<context>
    <name>bps::widgets::ChartPlot</name>
    <message>
        <source>Export this plot (PNG, SVG, PDF)…</source>
        <translation>Bu grafiği dışa aktar (PNG, SVG, PDF)…</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>Grafiği dışa aktar</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)</source>
        <translation>PNG görüntüsü (*.png);;SVG çizimi (*.svg);;PDF belgesi (*.pdf)</translation>
    </message>
</context>
<context>
    <name>bps::widgets::DiagnosticsTable</name>
    <message>
        <source>R-hat</source>
        <translation>R-hat</translation>
    </message>
    <message>
        <source>bulk ESS</source>
        <translation>gövde ESS</translation>
    </message>
    <message>
        <source>tail ESS</source>
        <translation>kuyruk ESS</translation>
    </message>
    <message>
        <source>MCSE</source>
        <translation>MCSE</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>ortalama</translation>
    </message>
    <message>
        <source>sd</source>
        <translation>std. sapma</translation>
    </message>
    <message>
        <source>Rank-normalised split R-hat (Vehtari et al. 2021); above %1 the chains have not mixed</source>
        <translation>Sıra-normalleştirilmiş bölünmüş R-hat (Vehtari vd. 2021); %1 üzerinde zincirler karışmamıştır</translation>
    </message>
    <message>
        <source>Effective sample size of the rank-normalised draws; below 100 per chain R-hat and the MCSE are not to be trusted</source>
        <translation>Sıra-normalleştirilmiş çekilişlerin etkin örneklem büyüklüğü; zincir başına 100 altında R-hat ve MCSE güvenilmez</translation>
    </message>
    <message>
        <source>Effective sample size of the 5% and 95% quantiles (the smaller)</source>
        <translation>yüzde 5 ve yüzde 95 yüzdeliklerinin etkin örneklem büyüklüğü (küçük olanı)</translation>
    </message>
    <message>
        <source>Monte Carlo standard error of the posterior mean: sd / sqrt(ESS)</source>
        <translation>Sonsal ortalamanın Monte Carlo standart hatası: sd / sqrt(ESS)</translation>
    </message>
    <message>
        <source>No draws after burn-in yet.</source>
        <translation>Isınma sonrasında henüz çekiliş yok.</translation>
    </message>
    <message>
        <source>R-hat above %1: the chains disagree</source>
        <translation>R-hat %1 üzerinde: zincirler uyuşmuyor</translation>
    </message>
    <message>
        <source>fewer than %1 effective draws (%2 per chain)</source>
        <translation>%1 etkin çekilişten az (zincir başına %2)</translation>
    </message>
    <message>
        <source>1 chain of %1 draws after burn-in</source>
        <translation>ısınma sonrasında %1 çekilişlik 1 zincir</translation>
    </message>
    <message>
        <source>%1 chains of %2 draws after burn-in each</source>
        <translation>ısınma sonrasında her biri %2 çekilişlik %1 zincir</translation>
    </message>
    <message>
        <source>1 parameter with R-hat &gt; %1</source>
        <translation>R-hat &gt; %1 olan 1 parametre</translation>
    </message>
    <message>
        <source>%1 parameters with R-hat &gt; %2</source>
        <translation>R-hat &gt; %2 olan %1 parametre</translation>
    </message>
    <message>
        <source>1 parameter with bulk ESS &lt; %1</source>
        <translation>gövde ESS &lt; %1 olan 1 parametre</translation>
    </message>
    <message>
        <source>%1 parameters with bulk ESS &lt; %2</source>
        <translation>gövde ESS &lt; %2 olan %1 parametre</translation>
    </message>
    <message>
        <source>no warnings</source>
        <translation>uyarı yok</translation>
    </message>
</context>
<context>
    <name>bps::widgets::EStopButton</name>
    <message>
        <source>EMERGENCY STOP
no device connected</source>
        <translation>ACİL DURDURMA
bağlı cihaz yok</translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>ACİL DURDURMA</translation>
    </message>
    <message>
        <source>EMERGENCY STOP  [%1]</source>
        <translation>ACİL DURDURMA  [%1]</translation>
    </message>
    <message>
        <source>EMERGENCY STOP
sending… waiting for the device</source>
        <translation>ACİL DURDURMA
gönderiliyor… cihaz bekleniyor</translation>
    </message>
    <message>
        <source>Emergency stop: torques to zero at once, latched on the device until Clear fault and Enable. Shortcut %1, from any window of the workbench.</source>
        <translation>Acil durdurma: torklar hemen sıfıra iner; cihazda Arızayı temizle ve Etkinleştir yapılana dek kilitli kalır. Kısayol %1, tezgâhın her penceresinden çalışır.</translation>
    </message>
    <message>
        <source>E-STOPPED (latched)
torques zero · Clear fault, then Enable</source>
        <translation>ACİL DURDURULDU (kilitli)
torklar sıfır · Arızayı temizle, sonra Etkinleştir</translation>
    </message>
</context>
<context>
    <name>bps::widgets::ExperimentForm</name>
    <message>
        <source>Experiment</source>
        <translation>Deney</translation>
    </message>
</context>
<context>
    <name>bps::widgets::FigureView</name>
    <message>
        <source>Figs. %1: %2</source>
        <translation>Şekiller %1: %2</translation>
    </message>
    <message>
        <source>Fig. %1: %2</source>
        <translation>Şekil %1: %2</translation>
    </message>
</context>
<context>
    <name>bps::widgets::FiveBarDrawing</name>
    <message>
        <source>The run diverged here: the state is not finite or the linkage cannot close.</source>
        <translation>Koşu burada ıraksadı: durum sonlu değil ya da mekanizma kapanamıyor.</translation>
    </message>
    <message>
        <source>tracking error %1 mm</source>
        <translation>izleme hatası %1 mm</translation>
    </message>
    <message>
        <source>motors q1 (left), q2 (right)</source>
        <translation>motorlar q1 (sol), q2 (sağ)</translation>
    </message>
    <message>
        <source>zoom on the circle</source>
        <translation>çembere yakınlaştırma</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>Pantograph (five-bar): blue proximal links turned by the motors, orange distal links; dashed blue: the reference (%1 mm circle); purple: the path traced so far; dashed red: the workspace box. The inset magnifies the circle.</source>
        <translation>Pantograf (beş çubuk): mavi, motorların döndürdüğü proksimal uzuvlar; turuncu, distal uzuvlar; kesikli mavi: referans (%1 mm çember); mor: şimdiye kadar çizilen yol; kesikli kırmızı: çalışma alanı kutusu. İç pencere çemberi büyütür.</translation>
    </message>
</context>
<context>
    <name>bps::widgets::HistogramPlot</name>
    <message>
        <source>samples after burn-in</source>
        <translation>ısınma sonrası örnekler</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>ortalama</translation>
    </message>
    <message>
        <source>value</source>
        <translation>değer</translation>
    </message>
    <message>
        <source>count</source>
        <translation>sayı</translation>
    </message>
    <message>
        <source>Number of equal-width bins between the smallest and largest sample</source>
        <translation>En küçük ve en büyük örnek arasındaki eşit genişlikli kutu sayısı</translation>
    </message>
    <message>
        <source>Bins:</source>
        <translation>Kutu sayısı:</translation>
    </message>
    <message>
        <source>%1 [%2]</source>
        <translation>%1 [%2]</translation>
    </message>
</context>
<context>
    <name>bps::widgets::MatrixEditor</name>
    <message>
        <source>%1: not a number: &apos;%2&apos;</source>
        <translation>%1: sayı değil: &apos;%2&apos;</translation>
    </message>
</context>
<context>
    <name>bps::widgets::NumberEditor</name>
    <message>
        <source>not a number: &apos;%1&apos;</source>
        <translation>sayı değil: &apos;%1&apos;</translation>
    </message>
</context>
<context>
    <name>bps::widgets::OptionEditor</name>
    <message>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <source>deg/s</source>
        <translation>°/s</translation>
    </message>
</context>
<context>
    <name>bps::widgets::ParameterPicker</name>
    <message>
        <source>All</source>
        <translation>Tümü</translation>
    </message>
    <message>
        <source>None</source>
        <translation>Hiçbiri</translation>
    </message>
    <message>
        <source>Choose the parameters whose traces and histograms are shown</source>
        <translation>İzleri ve histogramları gösterilecek parametreleri seçin</translation>
    </message>
    <message>
        <source>◀ previous %1</source>
        <translation>◀ önceki %1</translation>
    </message>
    <message>
        <source>Show the %1 parameters before these</source>
        <translation>Bunlardan önceki %1 parametreyi göster</translation>
    </message>
    <message>
        <source>next %1 ▶</source>
        <translation>sonraki %1 ▶</translation>
    </message>
    <message>
        <source>Show the next %1 parameters</source>
        <translation>Sonraki %1 parametreyi göster</translation>
    </message>
    <message>
        <source>Parameters shown:</source>
        <translation>Gösterilen parametreler:</translation>
    </message>
    <message>
        <source>%1, …, %2</source>
        <translation>%1, …, %2</translation>
    </message>
    <message>
        <source>none</source>
        <translation>yok</translation>
    </message>
    <message>
        <source>%1 (%2 of %3)</source>
        <translation>%1 (%3 içinden %2)</translation>
    </message>
</context>
<context>
    <name>bps::widgets::PathPlot</name>
    <message>
        <source>reference</source>
        <translation>referans</translation>
    </message>
    <message>
        <source>actual</source>
        <translation>gerçekleşen</translation>
    </message>
    <message>
        <source>End-effector path</source>
        <translation>Uç işlevci yörüngesi</translation>
    </message>
    <message>
        <source>x [mm]</source>
        <translation>x [mm]</translation>
    </message>
    <message>
        <source>y [mm]</source>
        <translation>y [mm]</translation>
    </message>
</context>
<context>
    <name>bps::widgets::PlantDrawing</name>
    <message>
        <source>t = %1 s</source>
        <translation>t = %1 s</translation>
    </message>
</context>
<context>
    <name>bps::widgets::PresetPicker</name>
    <message>
        <source>%1 (default)</source>
        <translation>%1 (varsayılan)</translation>
    </message>
    <message>
        <source>Load one of the experiments that ship with the program</source>
        <translation>Programla birlikte gelen deneylerden birini yükle</translation>
    </message>
</context>
<context>
    <name>bps::widgets::ReturnCurvePlot</name>
    <message>
        <source>run</source>
        <translation>koşu</translation>
    </message>
    <message>
        <source>iteration</source>
        <translation>iterasyon</translation>
    </message>
    <message>
        <source>log J_hat</source>
        <translation>log J_hat</translation>
    </message>
    <message>
        <source>%1 (mean ± 1 sd)</source>
        <translation>%1 (ortalama ± 1 ss)</translation>
    </message>
</context>
<context>
    <name>bps::widgets::SmcStageHistogramPlot</name>
    <message>
        <source>value</source>
        <translation>değer</translation>
    </message>
    <message>
        <source>%1 [%2]</source>
        <translation>%1 [%2]</translation>
    </message>
    <message>
        <source>stage %1, β %2</source>
        <translation>aşama %1, β %2</translation>
    </message>
</context>
<context>
    <name>bps::widgets::SmcStagePage</name>
    <message>
        <source>No stage yet.</source>
        <translation>Henüz aşama yok.</translation>
    </message>
    <message>
        <source>stage %1, β %2</source>
        <translation>aşama %1, β %2</translation>
    </message>
    <message>
        <source>No complete stage yet.</source>
        <translation>Henüz tamamlanmış aşama yok.</translation>
    </message>
    <message numerus="yes">
        <source>Newest stage %1: temperature β = %2, log evidence %3; %n particles per stage. Below, each parameter&apos;s population at the first, some intermediate and the newest stage, lighter to darker:</source>
        <translation>
            <numerusform>En yeni aşama %1: sıcaklık β = %2, log kanıt %3; aşama başına %n parçacık. Aşağıda her parametrenin ilk, bazı ara ve en yeni aşamadaki popülasyonu, açıktan koyuya:</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>bps::widgets::SmcStageRatePlot</name>
    <message>
        <source>ESS</source>
        <translation>ESS</translation>
    </message>
    <message>
        <source>acceptance</source>
        <translation>kabul</translation>
    </message>
    <message>
        <source>target</source>
        <translation>hedef</translation>
    </message>
    <message>
        <source>ESS and acceptance per stage</source>
        <translation>Aşama başına ESS ve kabul</translation>
    </message>
    <message>
        <source>stage</source>
        <translation>aşama</translation>
    </message>
    <message>
        <source>fraction of M</source>
        <translation>M&apos;nin kesri</translation>
    </message>
</context>
<context>
    <name>bps::widgets::SmcStageTemperaturePlot</name>
    <message>
        <source>temperature β</source>
        <translation>sıcaklık β</translation>
    </message>
    <message>
        <source>β</source>
        <translation>β</translation>
    </message>
    <message>
        <source>Temperature β per stage</source>
        <translation>Aşama başına sıcaklık β</translation>
    </message>
    <message>
        <source>stage</source>
        <translation>aşama</translation>
    </message>
    <message>
        <source>log scale</source>
        <translation>logaritmik ölçek</translation>
    </message>
    <message>
        <source>Temperatures on a log axis: the early stages&apos; small steps show (stage 0, β = 0, is drawn on the linear axis only)</source>
        <translation>Sıcaklıklar logaritmik eksende: erken aşamaların küçük adımları görünür (aşama 0, β = 0, yalnızca doğrusal eksende çizilir)</translation>
    </message>
</context>
<context>
    <name>bps::widgets::StripChart</name>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
</context>
<context>
    <name>bps::widgets::TelemetryPanel</name>
    <message>
        <source>No episode yet: telemetry appears here while the device runs one.</source>
        <translation>Henüz bölüm yok: cihaz bir bölüm çalıştırırken telemetri burada görünür.</translation>
    </message>
    <message>
        <source>tracking error</source>
        <translation>izleme hatası</translation>
    </message>
    <message>
        <source>|e| [mm]</source>
        <translation>|e| [mm]</translation>
    </message>
    <message>
        <source>applied torques</source>
        <translation>uygulanan torklar</translation>
    </message>
    <message>
        <source>τ1 [N m]</source>
        <translation>τ1 [N m]</translation>
    </message>
    <message>
        <source>τ2 [N m]</source>
        <translation>τ2 [N m]</translation>
    </message>
    <message>
        <source>Episode %1</source>
        <translation>Bölüm %1</translation>
    </message>
    <message>
        <source>Episode %1: %2 s of telemetry, tracking error %3 mm</source>
        <translation>Bölüm %1: %2 s telemetri, izleme hatası %3 mm</translation>
    </message>
</context>
<context>
    <name>bps::widgets::TextEditor</name>
    <message>
        <source>expected a whole number from 0 to %1, got &apos;%2&apos;</source>
        <translation>0 ile %1 arasında bir tamsayı bekleniyordu, &apos;%2&apos; verildi</translation>
    </message>
</context>
<context>
    <name>bps::widgets::TimeGroupChart</name>
    <message>
        <source>%1: 90% band</source>
        <translation>%1: %90 bandı</translation>
    </message>
    <message>
        <source>%1: median</source>
        <translation>%1: ortanca</translation>
    </message>
</context>
<context>
    <name>bps::widgets::TimeResponsePlot</name>
    <message>
        <source>Tick the signals to show</source>
        <translation>Gösterilecek sinyalleri işaretleyin</translation>
    </message>
    <message>
        <source>Test run</source>
        <translation>Test koşusu</translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation>zaman [s]</translation>
    </message>
    <message>
        <source>reward</source>
        <translation>ödül</translation>
    </message>
    <message>
        <source>Test run at iteration %1, θ = (%2)</source>
        <translation>%1. iterasyondaki test koşusu, θ = (%2)</translation>
    </message>
    <message numerus="yes">
        <source>… %n values in all</source>
        <translation>
            <numerusform>… toplam %n değer</numerusform>
        </translation>
    </message>
    <message>
        <source>posterior band</source>
        <translation>sonsal bant</translation>
    </message>
    <message>
        <source>Noise-free test runs of posterior draws after burn-in: their median (dotted) and 90% band (shaded) beside the point estimate&apos;s run</source>
        <translation>Isınma sonrası sonsal çekilişlerin gürültüsüz test koşuları: nokta tahmininin koşusunun yanında medyanları (noktalı) ve yüzde 90 bandı (gölgeli)</translation>
    </message>
    <message>
        <source>posterior band (%1 draws)</source>
        <translation>sonsal bant (%1 çekiliş)</translation>
    </message>
    <message>
        <source>Tick a signal in the list to show it.</source>
        <translation>Göstermek için listeden bir sinyal işaretleyin.</translation>
    </message>
    <message>
        <source>Export this plot (PNG, SVG, PDF)…</source>
        <translation>Bu grafiği dışa aktar (PNG, SVG, PDF)…</translation>
    </message>
    <message>
        <source>shaded: 90% band of %1 posterior draws&apos; test runs; dotted: their median</source>
        <translation>gölgeli: %1 sonsal çekilişin test koşularının %90 bandı; noktalı: ortancaları</translation>
    </message>
    <message numerus="yes">
        <source>%n signals</source>
        <translation>
            <numerusform>%n sinyal</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 [%2]</source>
        <translation>%1 [%2]</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>Grafiği dışa aktar</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)</source>
        <translation>PNG görüntüsü (*.png);;SVG çizimi (*.svg);;PDF belgesi (*.pdf)</translation>
    </message>
</context>
<context>
    <name>bps::widgets::TracePlot</name>
    <message>
        <source>burn-in</source>
        <translation>ısınma</translation>
    </message>
    <message>
        <source>samples</source>
        <translation>örnekler</translation>
    </message>
    <message>
        <source>running mean</source>
        <translation>birikimli ortalama</translation>
    </message>
    <message>
        <source>iteration</source>
        <translation>iterasyon</translation>
    </message>
    <message>
        <source>value</source>
        <translation>değer</translation>
    </message>
    <message>
        <source>%1 [%2]</source>
        <translation>%1 [%2]</translation>
    </message>
</context>
<context>
    <name>bps::widgets::XyPathView</name>
    <message>
        <source>path (blue) against the reference (grey)</source>
        <translation>yol (mavi) ve referans (gri)</translation>
    </message>
</context>
<context>
    <name>bps::workbench::CompareWindow</name>
    <message>
        <source>Compare algorithms</source>
        <translation>Algoritmaları karşılaştır</translation>
    </message>
    <message>
        <source>The presets sharing a comparison group: one plant and reward, several algorithms with equal rollout budgets.</source>
        <translation>Aynı karşılaştırma grubunu paylaşan hazır ayarlar: tek bir sistem ve ödül, eşit benzetim (rollout) bütçeli birkaç algoritma.</translation>
    </message>
    <message>
        <source>Independent runs per algorithm (seeds seed, seed + 1, ...); the thesis averages over 5.</source>
        <translation>Algoritma başına bağımsız koşu sayısı (tohumlar: seed, seed + 1, ...); tez 5 koşunun ortalamasını alır.</translation>
    </message>
    <message>
        <source>as in the preset</source>
        <translation>hazır ayardaki gibi</translation>
    </message>
    <message>
        <source>Iterations per run; fewer make a quick classroom comparison.</source>
        <translation>Koşu başına iterasyon sayısı; daha az iterasyon, derste hızlı bir karşılaştırma sağlar.</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Başlat</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Durdur</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Dışa aktar…</translation>
    </message>
    <message>
        <source>Group:</source>
        <translation>Grup:</translation>
    </message>
    <message>
        <source>Runs:</source>
        <translation>Koşu sayısı:</translation>
    </message>
    <message>
        <source>Iterations:</source>
        <translation>İterasyon sayısı:</translation>
    </message>
    <message>
        <source>Return per iteration (mean ± one standard deviation over runs)</source>
        <translation>İterasyon başına getiri (koşular üzerinden ortalama ± bir standart sapma)</translation>
    </message>
    <message>
        <source>iteration</source>
        <translation>iterasyon</translation>
    </message>
    <message>
        <source>return R</source>
        <translation>getiri R</translation>
    </message>
    <message>
        <source>Export the comparison to a folder</source>
        <translation>Karşılaştırmayı bir klasöre dışa aktar</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Dışa aktarma başarısız oldu</translation>
    </message>
    <message>
        <source>Exported to %1</source>
        <translation>%1 klasörüne dışa aktarıldı</translation>
    </message>
    <message>
        <source>Error: %1</source>
        <translation>Hata: %1</translation>
    </message>
    <message>
        <source>Running %1 algorithms × %2 runs…</source>
        <translation>%1 algoritma × %2 koşu çalıştırılıyor…</translation>
    </message>
    <message>
        <source>Stopped after %1 runs.</source>
        <translation>%1 koşudan sonra durduruldu.</translation>
    </message>
    <message>
        <source>Done: %1 runs.</source>
        <translation>Tamamlandı: %1 koşu.</translation>
    </message>
    <message>
        <source>algorithm</source>
        <translation>algoritma</translation>
    </message>
    <message>
        <source>preset</source>
        <translation>hazır ayar</translation>
    </message>
    <message>
        <source>IAE %1 (Σ|x|)</source>
        <translation>IAE %1 (Σ|x|)</translation>
    </message>
    <message>
        <source>balanced</source>
        <translation>dengelenen</translation>
    </message>
    <message>
        <source>thesis</source>
        <translation>tez</translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <source>cannot create the folder %1</source>
        <translation>%1 klasörü oluşturulamıyor</translation>
    </message>
    <message>
        <source>IAE %1 (mm·s)</source>
        <translation>IAE %1 (mm·s)</translation>
    </message>
    <message>
        <source>Figures</source>
        <translation>Şekiller</translation>
    </message>
    <message>
        <source>Make one of the thesis&apos; figures from this group, with these runs and iterations</source>
        <translation>Bu gruptan, bu koşu ve yineleme sayılarıyla tezin şekillerinden birini üret</translation>
    </message>
    <message>
        <source>100 starts</source>
        <translation>100 başlangıç</translation>
    </message>
    <message>
        <source>The share of 100 noise-free test runs of each run&apos;s answer, from random starts of the plant&apos;s initial distribution, that balanced; the mean over the runs.</source>
        <translation>Her koşunun yanıtının, sistemin başlangıç dağılımından rastgele başlangıçlarla yapılan 100 gürültüsüz test koşusundan dengede kalanların payı; koşular üzerinden ortalama.</translation>
    </message>
</context>
<context>
    <name>bps::workbench::CompareWorker</name>
    <message>
        <source>A comparison is already running.</source>
        <translation>Zaten çalışan bir karşılaştırma var.</translation>
    </message>
    <message>
        <source>Choose at least one experiment and one run.</source>
        <translation>En az bir deney ve bir koşu seçin.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>bps::workbench::FigureWindow</name>
    <message>
        <source>the comparison group %1</source>
        <translation>%1 karşılaştırma grubu</translation>
    </message>
    <message>
        <source>the preset(s) %1</source>
        <translation>%1 hazır ayar(lar)ı</translation>
    </message>
    <message>
        <source>Thesis Fig. %1, made from %2; the thesis shows %3 run(s) per algorithm.</source>
        <translation>Tez Şekil %1, %2 ile üretilir; tez algoritma başına %3 koşu gösterir.</translation>
    </message>
    <message>
        <source>Fig. %1 – %2</source>
        <translation>Şekil %1 – %2</translation>
    </message>
    <message>
        <source>Fig. %1 is not made: %2</source>
        <translation>Şekil %1 üretilmez: %2</translation>
    </message>
    <message>
        <source>Thesis figures</source>
        <translation>Tez şekilleri</translation>
    </message>
    <message>
        <source>The thesis&apos; figures that come from runs. Not made (drawings and photographs):
%1</source>
        <translation>Tezin koşulardan gelen şekilleri. Üretilmeyenler (çizimler ve fotoğraflar):
%1</translation>
    </message>
    <message>
        <source>Independent runs per algorithm (seeds seed, seed + 1, ...); the sd bands of the convergence figures need at least 2.</source>
        <translation>Algoritma başına bağımsız koşular (tohumlar seed, seed + 1, ...); yakınsama şekillerinin standart sapma bantları en az 2 koşu ister.</translation>
    </message>
    <message>
        <source>full (as in the thesis)</source>
        <translation>tam (tezdeki gibi)</translation>
    </message>
    <message>
        <source>1/10 of the iterations (quick look)</source>
        <translation>yinelemelerin 1/10’u (hızlı bakış)</translation>
    </message>
    <message>
        <source>1/100 of the iterations (a glance)</source>
        <translation>yinelemelerin 1/100’ü (göz atma)</translation>
    </message>
    <message>
        <source>Every algorithm runs this fraction of its iterations, so that the equal load between them is kept; the shape shows, the final values are not the thesis&apos;.</source>
        <translation>Her algoritma yinelemelerinin bu kesrini koşar, böylece aralarındaki eşit yük korunur; şekil görünür, son değerler tezinkiler değildir.</translation>
    </message>
    <message>
        <source>Make</source>
        <translation>Üret</translation>
    </message>
    <message>
        <source>Run the figure&apos;s presets and draw it</source>
        <translation>Şeklin hazır ayarlarını koş ve çiz</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Durdur</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Dışa aktar…</translation>
    </message>
    <message>
        <source>Write the figure as PNG, SVG and PDF and its numbers as CSV into a folder</source>
        <translation>Şekli PNG, SVG ve PDF olarak, sayılarını CSV olarak bir klasöre yaz</translation>
    </message>
    <message>
        <source>&amp;Figure:</source>
        <translation>&amp;Şekil:</translation>
    </message>
    <message>
        <source>&amp;Runs:</source>
        <translation>&amp;Koşular:</translation>
    </message>
    <message>
        <source>&amp;Iterations:</source>
        <translation>&amp;Yinelemeler:</translation>
    </message>
    <message>
        <source>Stopped at %p%</source>
        <translation>%p% noktasında durduruldu</translation>
    </message>
    <message>
        <source>Stopped; the figure shown (if any) is the one made before.</source>
        <translation>Durduruldu; gösterilen şekil (varsa) daha önce üretilendir.</translation>
    </message>
    <message>
        <source>Error: %1</source>
        <translation>Hata: %1</translation>
    </message>
    <message>
        <source>%1 of the iterations</source>
        <translation>yinelemelerin %1 kadarı</translation>
    </message>
    <message>
        <source>Choose a figure first.</source>
        <translation>Önce bir şekil seçin.</translation>
    </message>
    <message>
        <source>%1 rollouts planned</source>
        <translation>%1 yürütme planlandı</translation>
    </message>
    <message>
        <source>Making Fig. %1…</source>
        <translation>Şekil %1 üretiliyor…</translation>
    </message>
    <message>
        <source>%1 of %2 rollouts, about %3 left</source>
        <translation>%1 / %2 yürütme, yaklaşık %3 kaldı</translation>
    </message>
    <message>
        <source>%1 rollouts in %2</source>
        <translation>%2 içinde %1 yürütme</translation>
    </message>
    <message>
        <source>Fig. %1 made in %2.</source>
        <translation>Şekil %1, %2 içinde üretildi.</translation>
    </message>
    <message>
        <source>there is no figure yet: press Make first</source>
        <translation>henüz şekil yok: önce Üret’e basın</translation>
    </message>
    <message>
        <source>Export the figure to a folder</source>
        <translation>Şekli bir klasöre dışa aktar</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Dışa aktarma başarısız oldu</translation>
    </message>
    <message>
        <source>Export failed: %1</source>
        <translation>Dışa aktarma başarısız oldu: %1</translation>
    </message>
    <message>
        <source>Exported %1.png, .svg, .pdf and .csv to %2</source>
        <translation>%1.png, .svg, .pdf ve .csv, %2 klasörüne dışa aktarıldı</translation>
    </message>
</context>
<context>
    <name>bps::workbench::FigureWorker</name>
    <message>
        <source>A figure is already being made.</source>
        <translation>Zaten bir şekil üretiliyor.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>bps::workbench::HardwareDock</name>
    <message>
        <source>not connected</source>
        <translation>bağlı değil</translation>
    </message>
    <message>
        <source>connecting…</source>
        <translation>bağlanıyor…</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>bağlı</translation>
    </message>
    <message>
        <source>LOST: no frames, reconnecting</source>
        <translation>KOPTU: çerçeve gelmiyor, yeniden bağlanıyor</translation>
    </message>
    <message>
        <source>refused: another host holds the device</source>
        <translation>reddedildi: cihaz başka bir bilgisayarda</translation>
    </message>
    <message>
        <source>idle (motors off)</source>
        <translation>boşta (motorlar kapalı)</translation>
    </message>
    <message>
        <source>homing</source>
        <translation>başlangıç konumuna gidiyor</translation>
    </message>
    <message>
        <source>ready (holding)</source>
        <translation>hazır (konumu tutuyor)</translation>
    </message>
    <message>
        <source>running an episode</source>
        <translation>bölüm çalışıyor</translation>
    </message>
    <message>
        <source>FAULTED (torques zero)</source>
        <translation>ARIZALI (torklar sıfır)</translation>
    </message>
    <message>
        <source>E-STOPPED (latched)</source>
        <translation>ACİL DURDURULDU (kilitli)</translation>
    </message>
    <message>
        <source>watchdog: the host was silent</source>
        <translation>bekçi zamanlayıcı: bilgisayardan ses çıkmadı</translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation>acil durdurma</translation>
    </message>
    <message>
        <source>left the workspace box</source>
        <translation>çalışma alanı kutusunun dışına çıktı</translation>
    </message>
    <message>
        <source>near a singularity</source>
        <translation>tekilliğe yakın</translation>
    </message>
    <message>
        <source>sensor fault</source>
        <translation>sensör arızası</translation>
    </message>
    <message>
        <source>disabled by the host</source>
        <translation>bilgisayar tarafından devre dışı bırakıldı</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Bağlantı</translation>
    </message>
    <message>
        <source>Link health</source>
        <translation>Bağlantı sağlığı</translation>
    </message>
    <message>
        <source>Link:</source>
        <translation>Bağlantı:</translation>
    </message>
    <message>
        <source>Device:</source>
        <translation>Cihaz:</translation>
    </message>
    <message>
        <source>Frames/s in / out:</source>
        <translation>Çerçeve/s gelen / giden:</translation>
    </message>
    <message>
        <source>Loss (last 5 s):</source>
        <translation>Kayıp (son 5 s):</translation>
    </message>
    <message>
        <source>CRC errors / other drops:</source>
        <translation>CRC hataları / diğer atılanlar:</translation>
    </message>
    <message>
        <source>Round trip:</source>
        <translation>Gidiş-dönüş süresi:</translation>
    </message>
    <message>
        <source>Last problem:</source>
        <translation>Son sorun:</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Cihaz</translation>
    </message>
    <message>
        <source>Enable</source>
        <translation>Etkinleştir</translation>
    </message>
    <message>
        <source>Motors on, holding position (from idle)</source>
        <translation>Motorlar açık, konum tutulur (boşta durumundan)</translation>
    </message>
    <message>
        <source>Home</source>
        <translation>Başlangıca git</translation>
    </message>
    <message>
        <source>Move to the home point cw and hold; episodes start from there</source>
        <translation>Başlangıç noktası cw’ye git ve orada dur; bölümler oradan başlar</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Durdur</translation>
    </message>
    <message>
        <source>End the running episode and hold position (not an emergency stop)</source>
        <translation>Çalışan bölümü bitir ve konumu tut (acil durdurma değildir)</translation>
    </message>
    <message>
        <source>Disable</source>
        <translation>Devre dışı bırak</translation>
    </message>
    <message>
        <source>Motors off, back to idle</source>
        <translation>Motorlar kapalı, boşta durumuna dön</translation>
    </message>
    <message>
        <source>Clear fault…</source>
        <translation>Arızayı temizle…</translation>
    </message>
    <message>
        <source>Leave the faulted or e-stopped state for idle (asks first)</source>
        <translation>Arızalı ya da acil durdurulmuş durumdan boşta durumuna geç (önce sorar)</translation>
    </message>
    <message>
        <source> N/m</source>
        <translation> N/m</translation>
    </message>
    <message>
        <source> N s/m</source>
        <translation> N s/m</translation>
    </message>
    <message>
        <source>Run test episode</source>
        <translation>Deneme bölümü çalıştır</translation>
    </message>
    <message>
        <source>One 5 s episode of plain PD with these gains on both axes, no exploration noise (needs Home first)</source>
        <translation>Her iki eksende bu kazançlarla, keşif gürültüsü olmadan 5 s’lik tek bir düz PD bölümü (önce Başlangıca git gerekir)</translation>
    </message>
    <message>
        <source>kp</source>
        <translation>kp</translation>
    </message>
    <message>
        <source>kd</source>
        <translation>kd</translation>
    </message>
    <message>
        <source>Live telemetry</source>
        <translation>Canlı telemetri</translation>
    </message>
    <message>
        <source>UDP (network)</source>
        <translation>UDP (ağ)</translation>
    </message>
    <message>
        <source>Serial port</source>
        <translation>Seri port</translation>
    </message>
    <message>
        <source>host:port of the device</source>
        <translation>cihazın sunucu:port adresi</translation>
    </message>
    <message>
        <source>The device&apos;s address, as in udp://HOST:PORT</source>
        <translation>Cihazın adresi, udp://HOST:PORT biçiminde</translation>
    </message>
    <message>
        <source>A serial device (a pseudo-terminal path such as /dev/pts/7 works too)</source>
        <translation>Bir seri cihaz (/dev/pts/7 gibi bir sözde uçbirim yolu da olur)</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Yenile</translation>
    </message>
    <message>
        <source>List the serial ports again</source>
        <translation>Seri portları yeniden listele</translation>
    </message>
    <message>
        <source>Baud rate (8N1, no flow control)</source>
        <translation>Baud hızı (8N1, akış denetimi yok)</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Bağlan</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Bağlantıyı kes</translation>
    </message>
    <message>
        <source>Close the link. The device&apos;s watchdog then turns its torques off.</source>
        <translation>Bağlantıyı kapat. Cihazın bekçi zamanlayıcısı ardından torkları kapatır.</translation>
    </message>
    <message>
        <source>Line:</source>
        <translation>Hat:</translation>
    </message>
    <message>
        <source>Address:</source>
        <translation>Adres:</translation>
    </message>
    <message>
        <source>Cannot connect: %1</source>
        <translation>Bağlanılamıyor: %1</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>%1 adresine bağlanılıyor…</translation>
    </message>
    <message>
        <source>Disconnected.</source>
        <translation>Bağlantı kesildi.</translation>
    </message>
    <message>
        <source>EMERGENCY STOP sent; it is re-sent until the device confirms zero torque.</source>
        <translation>ACİL DURDURMA gönderildi; cihaz sıfır torku onaylayana dek yeniden gönderilir.</translation>
    </message>
    <message>
        <source>Clear fault</source>
        <translation>Arızayı temizle</translation>
    </message>
    <message>
        <source>Clear the device&apos;s fault or emergency stop?

The device goes to idle with its motors off; nothing moves until you press Enable. Make sure the robot and its workspace are safe first.</source>
        <translation>Cihazın arızası ya da acil durdurması temizlensin mi?

Cihaz motorları kapalı olarak boşta durumuna geçer; Etkinleştir’e basana dek hiçbir şey hareket etmez. Önce robotun ve çalışma alanının güvenli olduğundan emin olun.</translation>
    </message>
    <message>
        <source>Clear fault cancelled; the device stays stopped.</source>
        <translation>Arıza temizleme iptal edildi; cihaz durmuş olarak kalır.</translation>
    </message>
    <message>
        <source>Set gains</source>
        <translation>Kazançları gönder</translation>
    </message>
    <message>
        <source>Start episode</source>
        <translation>Bölümü başlat</translation>
    </message>
    <message>
        <source>Episode %1 ended: %2 after %3 ticks%4</source>
        <translation>Bölüm %1 bitti: %3 adımdan sonra %2%4</translation>
    </message>
    <message>
        <source>%1: done (device %2)</source>
        <translation>%1: tamam (cihaz %2)</translation>
    </message>
    <message>
        <source>%1: no answer from the device</source>
        <translation>%1: cihazdan yanıt yok</translation>
    </message>
    <message>
        <source>%1 refused: %2 (device %3)</source>
        <translation>%1 reddedildi: %2 (cihaz %3)</translation>
    </message>
    <message>
        <source>EMERGENCY STOP confirmed by the device in %1 ms: torques zero, latched.</source>
        <translation>ACİL DURDURMA cihaz tarafından %1 ms içinde onaylandı: torklar sıfır, kilitli.</translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>, homed</source>
        <translation>, başlangıçta</translation>
    </message>
    <message>
        <source> — %1</source>
        <translation> — %1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%%1</translation>
    </message>
    <message>
        <source>%1 ms (max %2 ms)</source>
        <translation>%1 ms (en çok %2 ms)</translation>
    </message>
    <message>
        <source>none</source>
        <translation>yok</translation>
    </message>
    <message>
        <source>Hardware</source>
        <translation>Donanım</translation>
    </message>
    <message>
        <source>Tuning session (chapter 6)</source>
        <translation>Ayar oturumu (6. bölüm)</translation>
    </message>
    <message>
        <source>Tune on the device…</source>
        <translation>Cihazda ayarla…</translation>
    </message>
    <message>
        <source>Run the experiment in the form (the pantograph, task-space PD, PMMH) with its episodes on the device; checkpointed into a folder you choose after every iteration</source>
        <translation>Formdaki deneyi (pantograf, görev uzayı PD, PMMH) bölümleri cihazda çalışarak yürüt; her yinelemeden sonra seçtiğiniz klasöre kontrol noktası yazılır</translation>
    </message>
    <message>
        <source>Resume session…</source>
        <translation>Oturumu sürdür…</translation>
    </message>
    <message>
        <source>Continue a session from its folder&apos;s checkpoint, where it stopped</source>
        <translation>Bir oturumu klasöründeki kontrol noktasından, kaldığı yerden sürdür</translation>
    </message>
    <message>
        <source>The plots in the middle show the session like a simulated run; Stop in the tool bar ends it.</source>
        <translation>Ortadaki grafikler oturumu benzetimli bir koşu gibi gösterir; araç çubuğundaki Durdur onu bitirir.</translation>
    </message>
    <message>
        <source>stopped by the host: the session&apos;s failure stop, or Stop</source>
        <translation>bilgisayar durdurdu: oturumun başarısızlık durdurması ya da Durdur</translation>
    </message>
</context>
<context>
    <name>bps::workbench::MainWindow</name>
    <message>
        <source>Bayesian Policy Search Workbench</source>
        <translation>Bayesçi Politika Arama Çalışma Ortamı</translation>
    </message>
    <message>
        <source>Run failed: %1</source>
        <translation>Koşu başarısız oldu: %1</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>&amp;Yeni</translation>
    </message>
    <message>
        <source>A new experiment from the default preset</source>
        <translation>Varsayılan hazır ayardan yeni bir deney</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Aç…</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>Kay&amp;det</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>&amp;Farklı Kaydet…</translation>
    </message>
    <message>
        <source>&amp;Export Everything…</source>
        <translation>&amp;Tümünü Dışa Aktar…</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>Write every plot (PNG, SVG, PDF) and the CSV files of the run into a folder</source>
        <translation>Koşunun tüm grafiklerini (PNG, SVG, PDF) ve CSV dosyalarını bir klasöre yaz</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>Çı&amp;kış</translation>
    </message>
    <message>
        <source>&amp;Start</source>
        <translation>&amp;Başlat</translation>
    </message>
    <message>
        <source>F5</source>
        <translation>F5</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>D&amp;uraklat</translation>
    </message>
    <message>
        <source>F6</source>
        <translation>F6</translation>
    </message>
    <message>
        <source>S&amp;tep</source>
        <translation>&amp;Adım</translation>
    </message>
    <message>
        <source>F10</source>
        <translation>F10</translation>
    </message>
    <message>
        <source>One iteration, then pause (for teaching)</source>
        <translation>Bir iterasyon yap, sonra duraklat (ders anlatımı için)</translation>
    </message>
    <message>
        <source>St&amp;op</source>
        <translation>&amp;Durdur</translation>
    </message>
    <message>
        <source>Shift+F5</source>
        <translation>Shift+F5</translation>
    </message>
    <message>
        <source>&amp;Compare Algorithms…</source>
        <translation>Algoritmaları &amp;Karşılaştır…</translation>
    </message>
    <message>
        <source>Ctrl+K</source>
        <translation>Ctrl+K</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Koşu</translation>
    </message>
    <message>
        <source>Speed: </source>
        <translation>Hız: </translation>
    </message>
    <message>
        <source>Full speed</source>
        <translation>Tam hız</translation>
    </message>
    <message>
        <source>%1 iterations/s</source>
        <translation>%1 iterasyon/s</translation>
    </message>
    <message>
        <source>Slow the run down for a demonstration</source>
        <translation>Gösterim için koşuyu yavaşlat</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Dosya</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>&amp;Son Açılanlar</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>&amp;Koşu</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Görünüm</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>&amp;Ayarlar</translation>
    </message>
    <message>
        <source>&amp;Language (applies on restart)</source>
        <translation>&amp;Dil (yeniden başlatınca geçerli olur)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Yardım</translation>
    </message>
    <message>
        <source>&amp;About</source>
        <translation>&amp;Hakkında</translation>
    </message>
    <message>
        <source>About the workbench</source>
        <translation>Çalışma ortamı hakkında</translation>
    </message>
    <message>
        <source>&lt;b&gt;Bayesian Policy Search Workbench&lt;/b&gt; %1&lt;p&gt;Learns the gains of a controller by sampling them from a posterior with pseudo-marginal Metropolis–Hastings (a particle filter estimates J(θ) = E[exp(κR)]), beside REINFORCE, GPOMDP and eNAC.</source>
        <translation>&lt;b&gt;Bayesçi Politika Arama Çalışma Ortamı&lt;/b&gt; %1&lt;p&gt;Bir denetleyicinin kazançlarını, sözde marjinal Metropolis–Hastings yöntemiyle sonsal dağılımdan örnekleyerek öğrenir (J(θ) = E[exp(κR)] bir parçacık filtresiyle kestirilir); karşılaştırma için REINFORCE, GPOMDP ve eNAC da sunulur.</translation>
    </message>
    <message>
        <source>Load one of the thesis&apos; experiments or the default</source>
        <translation>Tezdeki deneylerden birini ya da varsayılanı yükle</translation>
    </message>
    <message>
        <source>Preset:</source>
        <translation>Hazır ayar:</translation>
    </message>
    <message>
        <source>Experiment</source>
        <translation>Deney</translation>
    </message>
    <message>
        <source>preset %1</source>
        <translation>hazır ayar %1</translation>
    </message>
    <message>
        <source>Could not open %1:
%2</source>
        <translation>%1 açılamadı:
%2</translation>
    </message>
    <message>
        <source>Open experiment</source>
        <translation>Deney aç</translation>
    </message>
    <message>
        <source>Save experiment</source>
        <translation>Deneyi kaydet</translation>
    </message>
    <message>
        <source>Could not save %1:
%2</source>
        <translation>%1 kaydedilemedi:
%2</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 kaydedildi</translation>
    </message>
    <message>
        <source>%1 — Bayesian Policy Search Workbench</source>
        <translation>%1 — Bayesçi Politika Arama Çalışma Ortamı</translation>
    </message>
    <message>
        <source>Cannot start: %1</source>
        <translation>Başlatılamıyor: %1</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>Hazır</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>Çalışıyor</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>Duraklatıldı</translation>
    </message>
    <message>
        <source>Finished</source>
        <translation>Tamamlandı</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Durduruldu</translation>
    </message>
    <message>
        <source>Failed</source>
        <translation>Başarısız</translation>
    </message>
    <message>
        <source>&amp;Resume</source>
        <translation>&amp;Sürdür</translation>
    </message>
    <message>
        <source>%1 / %2 iterations · %3 it/s · %4 left</source>
        <translation>%1 / %2 iterasyon · %3 iter/s · %4 kaldı</translation>
    </message>
    <message>
        <source>Start learning</source>
        <translation>Öğrenmeyi başlat</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(yok)</translation>
    </message>
    <message>
        <source>Experiment files (*.json);;All files (*)</source>
        <translation>Deney dosyaları (*.json);;Tüm dosyalar (*)</translation>
    </message>
    <message>
        <source>Experiment files (*.json)</source>
        <translation>Deney dosyaları (*.json)</translation>
    </message>
    <message>
        <source>Export everything to a folder</source>
        <translation>Her şeyi bir klasöre dışa aktar</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Dışa aktar</translation>
    </message>
    <message>
        <source>Export failed: %1</source>
        <translation>Dışa aktarma başarısız oldu: %1</translation>
    </message>
    <message>
        <source>Exported to %1</source>
        <translation>%1 klasörüne dışa aktarıldı</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Dil</translation>
    </message>
    <message>
        <source>The language will change when the workbench is restarted.</source>
        <translation>Dil, çalışma ortamı yeniden başlatıldığında değişecek.</translation>
    </message>
    <message>
        <source>there is no run to export yet: start one first</source>
        <translation>dışa aktarılacak bir koşu henüz yok: önce bir koşu başlatın</translation>
    </message>
    <message>
        <source>Resume the tuning session in a folder</source>
        <translation>Bir klasördeki ayar oturumunu sürdür</translation>
    </message>
    <message>
        <source>A folder for the tuning session&apos;s checkpoint</source>
        <translation>Ayar oturumunun kontrol noktası için bir klasör</translation>
    </message>
    <message>
        <source>Tuning session</source>
        <translation>Ayar oturumu</translation>
    </message>
    <message>
        <source>a run is in progress: stop it first</source>
        <translation>bir koşu sürüyor: önce onu durdurun</translation>
    </message>
    <message>
        <source>the experiment is not valid: %1</source>
        <translation>deney geçerli değil: %1</translation>
    </message>
    <message>
        <source>no device connected: connect in the Hardware dock first</source>
        <translation>bağlı cihaz yok: önce Donanım panelinden bağlanın</translation>
    </message>
    <message>
        <source>the session did not start</source>
        <translation>oturum başlamadı</translation>
    </message>
    <message>
        <source>Resumed from %1 after iteration %2.</source>
        <translation>%1 klasöründen %2. yinelemeden sonra sürdürüldü.</translation>
    </message>
    <message>
        <source>Tuning on the device; checkpoint in %1.</source>
        <translation>Cihazda ayarlanıyor; kontrol noktası %1 içinde.</translation>
    </message>
    <message>
        <source>Cannot start the tuning session: %1</source>
        <translation>Ayar oturumu başlatılamıyor: %1</translation>
    </message>
    <message>
        <source>Paused for the operator: %1
(Resume in the tool bar continues the session.)</source>
        <translation>Operatör için duraklatıldı: %1
(Araç çubuğundaki Sürdür oturumu devam ettirir.)</translation>
    </message>
    <message>
        <source>F&amp;igures</source>
        <translation>Şe&amp;killer</translation>
    </message>
    <message>
        <source>&amp;Thesis figures…</source>
        <translation>&amp;Tez şekilleri…</translation>
    </message>
    <message>
        <source>Make any of the thesis&apos; figures from its presets, and export it</source>
        <translation>Tezin herhangi bir şeklini hazır ayarlarından üret ve dışa aktar</translation>
    </message>
    <message>
        <source>Not made (drawings and photographs)</source>
        <translation>Üretilmeyenler (çizimler ve fotoğraflar)</translation>
    </message>
</context>
<context>
    <name>bps::workbench::ResultsView</name>
    <message>
        <source>Samples discarded as burn-in, as a share of the iterations so far. 75 % keeps the last quarter, the thesis&apos; point estimate.</source>
        <translation>Isınma (burn-in) olarak atılan örneklerin, şimdiye kadarki iterasyonlara oranı. Yüzde 75, tezdeki nokta kestirimi olan son çeyreği tutar.</translation>
    </message>
    <message>
        <source>Traces</source>
        <translation>İzler</translation>
    </message>
    <message>
        <source>Histograms</source>
        <translation>Histogramlar</translation>
    </message>
    <message>
        <source>Return</source>
        <translation>Getiri</translation>
    </message>
    <message>
        <source>Acceptance</source>
        <translation>Kabul</translation>
    </message>
    <message>
        <source>Time response</source>
        <translation>Zaman yanıtı</translation>
    </message>
    <message>
        <source>Path</source>
        <translation>Yörünge</translation>
    </message>
    <message>
        <source>Animation</source>
        <translation>Animasyon</translation>
    </message>
    <message>
        <source>Burn-in (traces and histograms):</source>
        <translation>Isınma (burn-in; izler ve histogramlar):</translation>
    </message>
    <message>
        <source>Adaptation</source>
        <translation>Uyarlama</translation>
    </message>
    <message>
        <source>Histograms per chain</source>
        <translation>Zincir başına histogramlar</translation>
    </message>
    <message>
        <source>One histogram line per chain instead of the pooled samples</source>
        <translation>Birleştirilmiş örnekler yerine zincir başına bir histogram çizgisi</translation>
    </message>
    <message>
        <source>Diagnostics</source>
        <translation>Tanılar</translation>
    </message>
    <message>
        <source>Autocorrelation</source>
        <translation>Otokorelasyon</translation>
    </message>
    <message>
        <source>Acceptance rate of chain 1 (of %1)</source>
        <translation>1. zincirin kabul oranı (%1 zincirden)</translation>
    </message>
    <message>
        <source>%1 rows in all, burn-in up to iteration %2; computed in %3 ms</source>
        <translation>toplam %1 satır, ısınma %2. iterasyona kadar; %3 ms içinde hesaplandı</translation>
    </message>
    <message>
        <source>Stages</source>
        <translation>Aşamalar</translation>
    </message>
    <message>
        <source>record, %1 a stage</source>
        <translation>kayıt, aşama başına %1</translation>
    </message>
    <message>
        <source>A tempered SMC run has no burn-in: the histograms, the diagnostics and the posterior band are of the newest complete stage&apos;s population (at the end, the weighted posterior sample), and the traces shade the stages before it. The Stages tab shows every stage.</source>
        <translation>Tavlanmış SMC koşusunda ısınma dönemi yoktur: histogramlar, tanılar ve sonsal bant en yeni tamamlanmış aşamanın popülasyonundandır (sonunda ağırlıklı sonsal örneklem) ve izler ondan önceki aşamaları gölgeler. Aşamalar sekmesi her aşamayı gösterir.</translation>
    </message>
    <message>
        <source>Burn-in: none for SMC (see the tooltip)</source>
        <translation>Isınma: SMC için yok (ipucuna bakın)</translation>
    </message>
    <message>
        <source>population of stage %1 (β %2)</source>
        <translation>aşama %1 popülasyonu (β %2)</translation>
    </message>
    <message>
        <source>no complete stage yet</source>
        <translation>henüz tamamlanmış aşama yok</translation>
    </message>
</context>
<context>
    <name>bps::workbench::RunController</name>
    <message>
        <source>no experiment to run</source>
        <translation>çalıştırılacak deney yok</translation>
    </message>
</context>
<context>
    <name>bps::workbench::ScriptedFigure</name>
    <message>
        <source>stopped</source>
        <translation>durduruldu</translation>
    </message>
    <message>
        <source>unknown figure</source>
        <translation>bilinmeyen şekil</translation>
    </message>
    <message>
        <source>%1 (Fig. %2): %3 rollouts…</source>
        <translation>%1 (Şekil %2): %3 yürütme…</translation>
    </message>
    <message>
        <source>%1 figure(s) made in %2, written to %3</source>
        <translation>%1 şekil %2 içinde üretildi, %3 klasörüne yazıldı</translation>
    </message>
    <message>
        <source>%1 of %2 figure(s) failed</source>
        <translation>%2 şeklin %1 tanesi başarısız oldu</translation>
    </message>
    <message>
        <source>%1: %2% (%3 of %4 rollouts), %5</source>
        <translation>%1: %%2 (%3 / %4 yürütme), %5</translation>
    </message>
    <message>
        <source>export to %1 failed: %2</source>
        <translation>%1 klasörüne dışa aktarma başarısız oldu: %2</translation>
    </message>
    <message>
        <source>%1: made in %2, wrote %3.png, .svg, .pdf, .csv</source>
        <translation>%1: %2 içinde üretildi, %3.png, .svg, .pdf, .csv yazıldı</translation>
    </message>
    <message>
        <source>bps-workbench: error: %1: %2</source>
        <translation>bps-workbench: hata: %1: %2</translation>
    </message>
</context>
<context>
    <name>bps::workbench::ScriptedRun</name>
    <message>
        <source>the run was stopped</source>
        <translation>koşu durduruldu</translation>
    </message>
    <message>
        <source>export to %1 failed: %2</source>
        <translation>%1 klasörüne dışa aktarma başarısız oldu: %2</translation>
    </message>
    <message>
        <source>exported to %1</source>
        <translation>%1 klasörüne dışa aktarıldı</translation>
    </message>
    <message>
        <source>the run could not start</source>
        <translation>koşu başlatılamadı</translation>
    </message>
</context>
</TS>
