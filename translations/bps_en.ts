<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_GB">
<context>
    <name>ChainColors</name>
    <message>
        <source>chain 1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>CsvTable</name>
    <message>
        <source>Cannot write &quot;%1&quot;: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sample table&apos;s columns have different lengths.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A sample has %1 parameters, the header %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The trajectory does not match its state and action names.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>FigureCatalog</name>
    <message>
        <source>Normalised average return for eNAC and GPOMDP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Closed-loop responses for eNAC</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Closed-loop responses for GPOMDP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Closed-loop responses for REINFORCE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trace plots for MCMC and gradient-based algorithms, interval reward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Histograms of the MCMC policy parameters, interval reward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Convergence at equal load, interval reward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A test run of each algorithm, interval reward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trace plots for MCMC and gradient-based algorithms, quadratic reward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Histograms of the MCMC policy parameters, quadratic reward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Convergence at equal load, quadratic reward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A test run of each algorithm, quadratic reward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MCMC traces with N = 1, 10 and 100 particles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MCMC return with N = 1, 10 and 100 particles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MCMC histograms with N = 1, 10 and 100 particles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MCMC with a small and a large Sigma_q, sigma = 2.5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MCMC with a small and a large Sigma_q, sigma = 1.5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Average return of MCMC and eNAC, 2-D manipulator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trace plots for MCMC, eNAC and adaptive PD, 2-D manipulator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Histograms of the MCMC policy parameters (last quarter), 2-D manipulator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tracking error in x and in y, 2-D manipulator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Circular reference and actual path, 2-D manipulator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trace plots of adaptive MCMC, ballbot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Histograms of adaptive MCMC, ballbot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Learned policy (theta_1, theta_2), adaptive MCMC, ballbot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Learned policy (theta_3, theta_4), adaptive MCMC, ballbot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Expected return of adaptive MCMC on a log scale, ballbot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Torque profiles of adaptive MCMC, ballbot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time responses of adaptive MCMC, ballbot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trace plots and average return, manipulator (chapter 6)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Position error in x and in y, manipulator (chapter 6)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Torque profiles generated by the motors (chapter 6)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Circular reference and actual path, manipulator (chapter 6)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>FigureExport</name>
    <message>
        <source>Cannot write &quot;%1&quot;: no temporary file for the table.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write &quot;%1&quot;: the temporary table failed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write &quot;%1&quot;: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot export the figure &quot;%1&quot;: its id must be a file name without a directory (&quot;fig-5.8&quot;).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot export the figure: the directory &quot;%1&quot; cannot be created.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>OptionSchema</name>
    <message>
        <source>Left proximal link</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>l1, driven by motor 1 (thesis 5.3.2: 225.14 mm).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right proximal link</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>l2, driven by motor 2 (thesis 5.3.2: 225.14 mm).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left distal link</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>l3 (thesis 5.3.2: 225.14 mm).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right distal link</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>l4 (thesis 5.3.2: 225.14 mm).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Base length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Distance between the motor axes (the thesis neglects it: 0).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left proximal mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Uniform bar (not in the thesis: 0.10 kg).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right proximal mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left distal mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Uniform bar (not in the thesis: 0.06 kg).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right distal mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End-effector mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Point mass of the handle and bearing at Q (0.02 kg).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motor inertia</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rotor and capstan reflected to each joint (1.35e-3 kg m²).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint friction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Viscous friction at each motor joint (0.002; the setup of 6.1 is built for low friction).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Torque limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each motor&apos;s torque saturates at +-this (1 N m).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Workspace x min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leaving the workspace box is a failure (eq. 5.18: -150 mm).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Workspace x max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Eq. (5.18): 150 mm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Workspace y min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Eq. (5.18): 25 mm below cw.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Workspace y max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Eq. (5.18): 70 mm above cw.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Circle centre x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cw, the circle&apos;s centre (0).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Circle centre y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cw (225.14 mm, the home point).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Circle radius</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Thesis 5.3.2: 20 mm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Circle period</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One revolution per 2.5 s (thesis 5.3.2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Radius ramp</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The radius grows over this time so the run starts at cw at rest (0.5 s; 0 = none).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Circle phase</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start angle on the circle, counter-clockwise.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Singularity margin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Failure when the five-bar&apos;s condition sine drops below this (0.1: about 5.7 deg from a singularity).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Controller period: 1 kHz (thesis 5.3.3, 6.3).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model mass scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The computed-torque model&apos;s masses and inertias are the plant&apos;s times this (1: the exact model).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model friction scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The model&apos;s friction is the plant&apos;s times this (0: no friction compensation).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Control law</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>computed_torque: the action is a task acceleration fed through the model (chapter 6); plain_pd: the action is a task force, tau = J^T a.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exploration noise</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sigma of the Gaussian noise on the task-space command (m/s² with computed torque, N with plain PD); test runs are noise-free.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest number of runs of Algorithm 9 (200).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Adaptation rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>eta of the MIT rule theta += eta e de/dtheta per time step (Alg. 9: 0.001).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The errors enter the update in this unit (1e-4 m = 0.1 mm), which sets eta&apos;s scale.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cost tolerance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop when J = 1/2 sum |e|^2 dt changes by less than this between runs.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error tolerance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop when the mean |e| changes by less than this between runs.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gain floor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every gain is kept &gt;= this (the projection of adaptive control).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The experiment&apos;s name (a preset&apos;s file stem).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Description</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One line saying what the experiment shows.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Comparison groups</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Comma-separated groups this experiment belongs to; the comparison view runs every member of a group side by side.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Horizon</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>steps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>n, time steps per episode (thesis 5.2: n = 1000 at dt = 0.01 s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Discount</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>gamma in the return R = sum_t gamma^(t-1) r_t, in (0, 1] (thesis 5.2: 0.99; 5.1: 0.9).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Inverse temperature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kappa &gt; 0 of the pseudo-posterior pi(theta) ~ mu(theta) E[exp(kappa R)] (SPEC.md 2; the thesis fixes 1). A smaller kappa flattens the target so that the chain moves.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seeds the run&apos;s random generator: same seed, same chain.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The system to control.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pole mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m in table 5.2 (0.5 kg).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cart mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>M in table 5.2 (0.5 kg).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pole length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>l in table 5.2: the full length of a uniform rod (0.6 m).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cart friction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>b in table 5.2: viscous friction on the cart velocity (0.1 N s/m; SPEC.md 3.1 puts it on p_dot, where its unit belongs).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gravity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>g in table 5.2 (9.81 m/s²).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sampling time of the RK4 integration, the action held over a step (thesis 5.2: 0.01 s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Initial angle spread</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>phi_1 ~ U(-w, w) (SPEC.md 3.1: 10 deg = 0.1745 rad; the thesis says only &quot;a given random state&quot;).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Initial position spread</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>p_1 ~ U(-w, w) (SPEC.md 3.1: 0.5 m).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Initial angular-rate spread</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>phi_dot_1 ~ U(-w, w) (0: the pole starts at rest).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Initial velocity spread</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>p_dot_1 ~ U(-w, w) (0: the cart starts at rest).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>State matrix of s_{t+1} = A s_t + B a_t + w_t (SPEC.md 3.4), ds x ds.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Input matrix, ds x da.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Process-noise covariance, w_t ~ N(0, W), positive semi-definite.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Initial mean, s_1 ~ N(m0, S0).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Initial covariance, positive semi-definite.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seconds per step, for time axes only (the model is discrete).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Policy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How theta maps a state to an action.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sigma, standard deviation of the Gaussian action noise, in the action&apos;s unit (N for the cart-pole; thesis 5.2: variance 4, sigma 2; test runs are noise-free).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error state</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The state whose negative is the error e (thesis 5.1: the pole angle).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error-rate state</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The state whose negative is the error rate e_dot (thesis 5.1: phi_dot).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error universe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>E: the error&apos;s membership functions span [-E, E], in the error state&apos;s unit (thesis 5.1: pi/2 rad).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error-rate universe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>D: the error rate&apos;s membership functions span [-D, D] (thesis 5.1: pi/4 rad/s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Output singleton</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>C: the rules&apos; output singletons are -2C, -C, 0, C, 2C in the action&apos;s unit (thesis 5.1: 10, i.e. -20 ... 20 N).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The per-step reward r(s, a).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>State weight of r = -(s^T Q s + a^T C a), eq. (5.13); ds x ds, positive semi-definite (thesis 5.2: diag(12, 1.25, 2, 0.25)).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Action weight of eq. (5.13); da x da (thesis 5.2: c = 0.01).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>State weights</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>w of r = -(sum_i w_i |s_i| + sum_j v_j |a_j|), eq. (5.9), one per state (thesis 5.1: 3, 0.85 on phi, phi_dot).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Action weights</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v of eq. (5.9), one per action (thesis 5.1: 0.1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Allowed region</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>[lower, upper] per state; leave a row empty for no bound. Interval reward: 0 inside, the outside reward elsewhere (eq. 5.12: |phi| &lt;= 12 deg, |p| &lt;= 1.5 m); absolute and bounded quadratic: leaving it ends the episode with the failure reward.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reward outside</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The interval reward outside the region, eq. (5.12): -10.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Failure reward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reward of the step that fails (leaves the region or the plant&apos;s limits); the episode then ends (eq. 5.18: -1e8).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reward of the step that leaves the region; the episode then ends (thesis 5.1: -1000).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Algorithm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How theta is searched for.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Iterations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MCMC iterations of Algorithm 6, one proposal each (thesis 5.2: 50,000).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gradient steps (thesis 5.2: 500; 5.1: 200).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Particles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N of Algorithm 7: particles per estimate of J(theta) (thesis 5.2: 1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resampling</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The particle filter&apos;s resampling scheme (Algorithm 7: multinomial).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ESS threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resample when the effective sample size falls below this fraction of N; 1 resamples at every step as Algorithm 7 does.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Proposal covariance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sigma_q, random-walk proposal covariance: theta&apos; ~ N(theta, Sigma_q) (Alg. 6; thesis 5.2: diag(10, 1, 1, 1)); positive definite.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prior mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m_mu of the prior mu(theta) = N(m_mu, Sigma_mu) (thesis 5.2: 0).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prior covariance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sigma_mu of the prior, positive definite (thesis 5.2: 1000 I).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Initial theta</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>theta^(0), where the chain or the gradient ascent starts.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Episodes per iteration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>H, episodes per gradient estimate (thesis 5.2: 100).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Learning rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>alpha of the fixed step theta += alpha g (Algorithms 1-3).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normalised step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>eps of the step alpha = sqrt(eps / g^T g): theta moves sqrt(eps) per iteration whatever the gradient&apos;s scale (SPEC.md 6).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Baseline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>optimal: the per-component optimal baseline (Algorithms 1, 2); none: plain returns. eNAC ignores it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cart-pole</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Inverted pendulum on a cart, thesis 5.2.1 (table 5.2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Linear-Gaussian</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>s&apos; = A s + B a + w, where J has a closed form: the plant that proves the estimators right (SPEC.md 3.4).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pantograph</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planar five-bar manipulator tracking a circle, thesis 5.3.2 and chapter 6.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Linear Gaussian</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a ~ N(K s, sigma^2 I), theta = K row by row (eq. 5.11).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fuzzy PD</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PD-type fuzzy controller, theta = the scaling gains (k_e, k_d), thesis 5.1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Task-space PD</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Computed-torque PD on the end-effector error, theta = (kp_x, kp_y, kd_x, kd_y), thesis 5.3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interval</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0 inside the region, a penalty outside, eq. (5.12).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Absolute value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weighted absolute states and actions, eq. (5.9).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quadratic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>-(s^T Q s + a^T C a), eq. (5.13).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bounded quadratic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quadratic inside a box, the failure reward and the end of the episode outside, eqs. (5.18), (5.19).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pseudo-marginal Metropolis-Hastings with a particle filter&apos;s estimate of J (Algorithms 6, 7).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Episodic likelihood-ratio gradient (Algorithm 1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Per-time-step likelihood-ratio gradient (Algorithm 2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Episodic natural actor-critic (Algorithm 3).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Adaptive PD</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Online gradient adaptation of PD gains by the MIT rule (Algorithm 9).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The published figure the comparison shows beside the measured one: figure (what it measures), value (or note, e.g. &quot;did not converge&quot;), unit and source (e.g. thesis table 5.3).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Adaptive MCMC</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>true: adaptive MCMC (Algorithm 8), a pre-run with the fixed Sigma_q, then Robbins-Monro adaptation of the proposal&apos;s scale and covariance (thesis 5.4); false: plain PMMH with Sigma_q throughout.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pre-run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Iterations with the fixed Sigma_q before the adaptation starts (thesis 5.4: 5000).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target acceptance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>alpha*, the acceptance rate the scale is driven towards, in (0, 1) (Algorithm 8: 0.234).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step-size exponent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a in the Robbins-Monro step lambda_k = (k + 1)^-a, in (0.5, 1] (Algorithm 8: 0.6); larger steps shrink faster.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Initial scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>s at the start of the adaptation; proposals are N(theta, s Sigma); &gt; 0 (default 2.38^2 / d).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Covariance jitter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Added to Sigma&apos;s diagonal, relative to its mean diagonal, until Sigma is positive definite; in (0, 1) (default 1e-9).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Freeze after</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The last iteration that adapts, after the pre-run; from then on the proposal is fixed. 0: never freeze.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ball radius</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>r_K of the ETH Rezero (SPEC.md 3.3: 0.125 m).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ball mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m_K (SPEC.md 3.3: 2.29 kg).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ball inertia</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Theta_K about the ball&apos;s centre (SPEC.md 3.3: 0.0239 kg m²).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Omniwheel radius</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>r_W (SPEC.md 3.3: 0.06 m).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Omniwheel inertia</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Theta_W of one omniwheel with its motor, about its axle (SPEC.md 3.3: 0.00315 kg m²).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Body mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m_AW, the body with the wheels&apos; masses (SPEC.md 3.3: 12.2 kg).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Body centre-of-mass height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>l, the body&apos;s centre of mass above the ball centre (SPEC.md 3.3: 0.339 m).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Body inertia x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Theta_x about the ball centre, body axes (SPEC.md 3.3: 2.026 kg m²).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Body inertia y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Theta_y about the ball centre (SPEC.md 3.3: 2.025 kg m²).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Body inertia z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Theta_z, the yaw inertia (SPEC.md 3.3: 0.092 kg m²).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wheel zenith angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>alpha, the omniwheels&apos; contact points from the ball&apos;s top (SPEC.md 3.3: 45 deg = 0.7854 rad).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>g (9.81 m/s²).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sampling time of the RK4 integration, the torques held over a step (thesis 5.4: 0.01 s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tilt limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>|phi_x| or |phi_y| beyond this is a failure (thesis eq. 5.19: 20 deg = 0.349 rad).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Initial roll</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The centre of phi_x&apos;s initial distribution (0: upright).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Initial pitch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The centre of phi_y&apos;s initial distribution (0: upright).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Initial tilt spread</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>phi_x, phi_y ~ U(-w, w) at the start of an episode (5 deg = 0.0873 rad), the body at rest.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Initial yaw spread</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>phi_z ~ U(-w, w) (0: the body starts facing x).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ballbot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A body balancing on a ball driven by three omniwheels, 3D, thesis 5.4 (ETH Rezero parameters, SPEC.md 3.3).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Chains</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Independent chains run in parallel, each with its own random numbers; chains after the first start at a draw from the prior (the thesis: 1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Noise correlation (rho)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Correlated pseudo-marginal MH: the estimator&apos;s random numbers move with theta, u&apos; = rho u + sqrt(1 - rho^2) eps, so estimates at nearby gains agree and far more proposals are accepted (try 0.99). 0 is ordinary PMMH.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Population</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>M theta-particles carried from the prior to the posterior (&gt;= 2; default 500).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N of Algorithm 7: particles per estimate of J(theta) for each theta-particle (thesis 5.2: 1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The particle filter resamples when its effective sample size falls below this fraction of N; 1 resamples at every step.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target ESS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The fraction of M each stage&apos;s reweighting keeps as effective sample size, in (0, 1); the next temperature is found by bisection (default 0.5).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fixed schedule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Optional fixed temperatures beta_1 &lt; ... &lt; beta_S, the last equal to the final beta; empty: adaptive temperatures.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Final beta</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The last temperature, in (0, 1]; 1 (default) targets the posterior mu(theta) J(theta), so kappa keeps its meaning.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Moves per stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>K pseudo-marginal MH moves of every particle at every stage (default 5).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Proposal scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>c of the moves&apos; random walk N(theta, c^2 Sigma), Sigma the population&apos;s covariance; 0 (default) means 2.38 / sqrt(d).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Correlated moves: each particle&apos;s estimator noise moves with it, u&apos; = rho u + sqrt(1 - rho^2) eps (try 0.99); 0 draws fresh noise. Needs a simulated plant.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stages at most</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The run stops after this many stages even before the final beta (default 100); an adaptive run usually ends much earlier.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>m_mu of the prior mu(theta) = N(m_mu, Sigma_mu) the population is drawn from (thesis 5.2: 0).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tempered SMC</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A population of gains carried from the prior to the posterior through tempered targets mu J^beta, with pseudo-marginal moves and the marginal likelihood on the way.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>PlotExport</name>
    <message>
        <source>Exported by the Bayesian policy search workbench</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no plot to export.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot export to &quot;%1&quot;: the file name must end in .png, .svg or .pdf.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write &quot;%1&quot;: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rendering the plot to &quot;%1&quot; failed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot export to &quot;%1&quot;: the PNG scale %2 is not in (0, %3].</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 min %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 h %2 min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot create the folder %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>RunObjective</name>
    <message>
        <source>Mean tracking error of the run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean |e| [mm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Average return of the batch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>average return R</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>iteration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>log Ĵ of the chain&apos;s state</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>log Ĵ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>log Ĵ of the population&apos;s particles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stage × population + particle</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>WorkbenchOptions</name>
    <message>
        <source>Bayesian policy search workbench: learn controller gains by MCMC.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the preset &lt;name&gt;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run &lt;k&gt; iterations instead of the preset&apos;s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>When the run ends, write all plots and CSV files to &lt;dir&gt;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start the run at once.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exit when the run (and export) is done.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measure event-loop latency, plot refresh rate and run speed, print them and exit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>User-interface language (en, tr).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An experiment file to open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--preset: unknown preset &apos;%1&apos; (bps presets lists them)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected at most one file, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>give either --preset or a file, not both</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--iterations: expected an integer &gt;= 1, got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--language: expected en or tr, got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the Compare window on the preset group &lt;group&gt; and start.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--view: expected one of %1, got &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--compare: unknown group &apos;%1&apos; (bps compare --list)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--runs: expected an integer from 1 to 100, got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect the Hardware dock to &lt;link&gt; (udp://HOST:PORT or serial:PATH?baud=B).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measure the emergency stop from the key press to the device&apos;s acknowledged zero torque against the emulator, print and exit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>E-stop presses for --estop-benchmark.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The bps-pantograph-emulator to start for --estop-benchmark.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>After --estop-benchmark, keep the window open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--link: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--trials: expected an integer from 1 to 1000, got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With --link: once connected, tune the experiment on the device, checkpointed into &lt;dir&gt; (resumed if &lt;dir&gt; holds a checkpoint).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--tune needs --link</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Runs per algorithm for --compare and --figure.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make the thesis figure &lt;id&gt; (fig-5.8, 5.8, a list 5.8,5.9 or all) headless and write ID.png, .svg, .pdf and .csv to the --export folder; without --export, open the Figures window on one figure and make it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>For --figure: run this fraction &lt;f&gt; in (0, 1] of every preset&apos;s iterations (equal load kept).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>For --figure: the PNG&apos;s size as a multiple &lt;s&gt; in (0, 8] of the figure&apos;s base size.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Print the thesis figures that can be made, and those that cannot with why, and exit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With --list-figures: print README&apos;s gallery section.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--figure: unknown figure &apos;%1&apos; (--list-figures lists them)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--figure: expected a figure id, got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--figure with several figures needs --export DIR (where the files go)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--fraction: expected a number in (0, 1], got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--png-scale: expected a number in (0, 8], got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--fraction and --png-scale need --figure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--markdown needs --list-figures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>give either --figure or --list-figures, not both</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the results tab &lt;name&gt; (traces, histograms, return, acceptance, adaptation, time, path, animation, diagnostics, autocorrelation, stages).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::AcceptancePlot</name>
    <message numerus="yes">
        <source>last %n proposals</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>cumulative</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Acceptance rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>iteration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>acceptance rate</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::AdaptationPlot</name>
    <message>
        <source>proposal scale s (right, log)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>proposal scale s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>iteration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>acceptance rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>acceptance, last %n proposals</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Acceptance and proposal scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Acceptance in a window growing with the run (fixed proposal: no scale)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>target %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>end of pre-run (%1)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::AnimationView</name>
    <message>
        <source>%1x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Playback speed relative to real time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag to move through the test run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 / %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause the animation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play the test run, looping at the end</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No drawing for this plant.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This run failed at step %1 (t = %2 s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No drawing for this plant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No test run to show yet</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::AutocorrelationPlot</name>
    <message>
        <source>lag [iterations]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>autocorrelation</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::BallbotDrawing</name>
    <message>
        <source>The run diverged here: the state is not finite.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>side view (x–z)
φy = %1°   ball x = %2 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1° fails</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>top view (x–y)
φx = %1°   φz = %2°   tilt %3°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>τ%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 N m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ballbot: side view (x–z) with the body (blue, COM dot at %1 m) and the ball (orange, r = %2 m) to scale, tilt from the dashed vertical; top view: the lean arrow (its length the tilt, the dashed ring %3°), wheels 1–3 turned by the yaw, the ball&apos;s track; bars: motor torques (full bar = %4 N m).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::BoxEditor</name>
    <message>
        <source>lower</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>upper</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: give both bounds as numbers or leave both empty, got &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::CartPoleDrawing</name>
    <message>
        <source>The run diverged here: the state is not finite.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>limit %1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>φ = %1°    p = %2 m    a = %3 N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cart-pole: pole %1 m drawn to scale, angle φ from upright; red posts: track limits; green arrow: force on the cart (longest = %2 N).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::ChartPlot</name>
    <message>
        <source>Export this plot (PNG, SVG, PDF)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::DiagnosticsTable</name>
    <message>
        <source>R-hat</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>bulk ESS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tail ESS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MCSE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sd</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rank-normalised split R-hat (Vehtari et al. 2021); above %1 the chains have not mixed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Effective sample size of the rank-normalised draws; below 100 per chain R-hat and the MCSE are not to be trusted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Effective sample size of the 5% and 95% quantiles (the smaller)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Monte Carlo standard error of the posterior mean: sd / sqrt(ESS)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No draws after burn-in yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R-hat above %1: the chains disagree</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fewer than %1 effective draws (%2 per chain)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1 chain of %1 draws after burn-in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 chains of %2 draws after burn-in each</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1 parameter with R-hat &gt; %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 parameters with R-hat &gt; %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1 parameter with bulk ESS &lt; %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 parameters with bulk ESS &lt; %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no warnings</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::EStopButton</name>
    <message>
        <source>EMERGENCY STOP
no device connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMERGENCY STOP  [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMERGENCY STOP
sending… waiting for the device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop: torques to zero at once, latched on the device until Clear fault and Enable. Shortcut %1, from any window of the workbench.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>E-STOPPED (latched)
torques zero · Clear fault, then Enable</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::ExperimentForm</name>
    <message>
        <source>Experiment</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::FigureView</name>
    <message>
        <source>Figs. %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fig. %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::FiveBarDrawing</name>
    <message>
        <source>The run diverged here: the state is not finite or the linkage cannot close.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tracking error %1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>motors q1 (left), q2 (right)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>zoom on the circle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pantograph (five-bar): blue proximal links turned by the motors, orange distal links; dashed blue: the reference (%1 mm circle); purple: the path traced so far; dashed red: the workspace box. The inset magnifies the circle.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::HistogramPlot</name>
    <message>
        <source>samples after burn-in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>count</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Number of equal-width bins between the smallest and largest sample</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bins:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 [%2]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::MatrixEditor</name>
    <message>
        <source>%1: not a number: &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::NumberEditor</name>
    <message>
        <source>not a number: &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::OptionEditor</name>
    <message>
        <source>deg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>deg/s</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::ParameterPicker</name>
    <message>
        <source>All</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>None</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the parameters whose traces and histograms are shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>◀ previous %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the %1 parameters before these</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>next %1 ▶</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the next %1 parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters shown:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, …, %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2 of %3)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::PathPlot</name>
    <message>
        <source>reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>actual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End-effector path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x [mm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>y [mm]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::PlantDrawing</name>
    <message>
        <source>t = %1 s</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::PresetPicker</name>
    <message>
        <source>%1 (default)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load one of the experiments that ship with the program</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::ReturnCurvePlot</name>
    <message>
        <source>run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>iteration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>log J_hat</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (mean ± 1 sd)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::SmcStageHistogramPlot</name>
    <message>
        <source>value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 [%2]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stage %1, β %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::SmcStagePage</name>
    <message>
        <source>No stage yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stage %1, β %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No complete stage yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Newest stage %1: temperature β = %2, log evidence %3; %n particles per stage. Below, each parameter&apos;s population at the first, some intermediate and the newest stage, lighter to darker:</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
<context>
    <name>bps::widgets::SmcStageRatePlot</name>
    <message>
        <source>ESS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>acceptance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ESS and acceptance per stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fraction of M</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::SmcStageTemperaturePlot</name>
    <message>
        <source>temperature β</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>β</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Temperature β per stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>log scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Temperatures on a log axis: the early stages&apos; small steps show (stage 0, β = 0, is drawn on the linear axis only)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::StripChart</name>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::TelemetryPanel</name>
    <message>
        <source>No episode yet: telemetry appears here while the device runs one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tracking error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>|e| [mm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>applied torques</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>τ1 [N m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>τ2 [N m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Episode %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Episode %1: %2 s of telemetry, tracking error %3 mm</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::TextEditor</name>
    <message>
        <source>expected a whole number from 0 to %1, got &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::TimeGroupChart</name>
    <message>
        <source>%1: 90% band</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: median</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::TimeResponsePlot</name>
    <message>
        <source>Tick the signals to show</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Test run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Test run at iteration %1, θ = (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>… %n values in all</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>posterior band</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Noise-free test runs of posterior draws after burn-in: their median (dotted) and 90% band (shaded) beside the point estimate&apos;s run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>posterior band (%1 draws)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tick a signal in the list to show it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export this plot (PNG, SVG, PDF)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>shaded: 90% band of %1 posterior draws&apos; test runs; dotted: their median</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n signals</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>%1 [%2]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::TracePlot</name>
    <message>
        <source>burn-in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>running mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>iteration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 [%2]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::widgets::XyPathView</name>
    <message>
        <source>path (blue) against the reference (grey)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::workbench::CompareWindow</name>
    <message>
        <source>Compare algorithms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The presets sharing a comparison group: one plant and reward, several algorithms with equal rollout budgets.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Independent runs per algorithm (seeds seed, seed + 1, ...); the thesis averages over 5.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>as in the preset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Iterations per run; fewer make a quick classroom comparison.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Group:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Runs:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Iterations:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Return per iteration (mean ± one standard deviation over runs)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>iteration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>return R</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export the comparison to a folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Running %1 algorithms × %2 runs…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped after %1 runs.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Done: %1 runs.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>algorithm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>preset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>IAE %1 (Σ|x|)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>balanced</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>thesis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot create the folder %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>IAE %1 (mm·s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make one of the thesis&apos; figures from this group, with these runs and iterations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>100 starts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The share of 100 noise-free test runs of each run&apos;s answer, from random starts of the plant&apos;s initial distribution, that balanced; the mean over the runs.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::workbench::CompareWorker</name>
    <message>
        <source>A comparison is already running.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose at least one experiment and one run.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::workbench::FigureWindow</name>
    <message>
        <source>the comparison group %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the preset(s) %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Thesis Fig. %1, made from %2; the thesis shows %3 run(s) per algorithm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fig. %1 – %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fig. %1 is not made: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Thesis figures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The thesis&apos; figures that come from runs. Not made (drawings and photographs):
%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Independent runs per algorithm (seeds seed, seed + 1, ...); the sd bands of the convergence figures need at least 2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>full (as in the thesis)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1/10 of the iterations (quick look)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1/100 of the iterations (a glance)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every algorithm runs this fraction of its iterations, so that the equal load between them is kept; the shape shows, the final values are not the thesis&apos;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run the figure&apos;s presets and draw it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the figure as PNG, SVG and PDF and its numbers as CSV into a folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Figure:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Runs:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Iterations:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped at %p%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped; the figure shown (if any) is the one made before.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of the iterations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a figure first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 rollouts planned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Making Fig. %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 rollouts, about %3 left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 rollouts in %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fig. %1 made in %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>there is no figure yet: press Make first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export the figure to a folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported %1.png, .svg, .pdf and .csv to %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::workbench::FigureWorker</name>
    <message>
        <source>A figure is already being made.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::workbench::HardwareDock</name>
    <message>
        <source>not connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connecting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LOST: no frames, reconnecting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>refused: another host holds the device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>idle (motors off)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>homing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ready (holding)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>running an episode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FAULTED (torques zero)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>E-STOPPED (latched)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>watchdog: the host was silent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>left the workspace box</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>near a singularity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sensor fault</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>disabled by the host</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Link</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Link health</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Link:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Device:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frames/s in / out:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loss (last 5 s):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CRC errors / other drops:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Round trip:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Last problem:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motors on, holding position (from idle)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Home</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move to the home point cw and hold; episodes start from there</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End the running episode and hold position (not an emergency stop)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motors off, back to idle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear fault…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leave the faulted or e-stopped state for idle (asks first)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> N/m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> N s/m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run test episode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One 5 s episode of plain PD with these gains on both axes, no exploration noise (needs Home first)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kp</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kd</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live telemetry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>UDP (network)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Serial port</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>host:port of the device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The device&apos;s address, as in udp://HOST:PORT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A serial device (a pseudo-terminal path such as /dev/pts/7 works too)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>List the serial ports again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Baud rate (8N1, no flow control)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close the link. The device&apos;s watchdog then turns its torques off.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Line:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Address:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot connect: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disconnected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMERGENCY STOP sent; it is re-sent until the device confirms zero torque.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear fault</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear the device&apos;s fault or emergency stop?

The device goes to idle with its motors off; nothing moves until you press Enable. Make sure the robot and its workspace are safe first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear fault cancelled; the device stays stopped.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set gains</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start episode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Episode %1 ended: %2 after %3 ticks%4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: done (device %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: no answer from the device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 refused: %2 (device %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMERGENCY STOP confirmed by the device in %1 ms: torques zero, latched.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>—</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, homed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> — %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ms (max %2 ms)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hardware</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tuning session (chapter 6)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tune on the device…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run the experiment in the form (the pantograph, task-space PD, PMMH) with its episodes on the device; checkpointed into a folder you choose after every iteration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resume session…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Continue a session from its folder&apos;s checkpoint, where it stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The plots in the middle show the session like a simulated run; Stop in the tool bar ends it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stopped by the host: the session&apos;s failure stop, or Stop</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::workbench::MainWindow</name>
    <message>
        <source>Bayesian Policy Search Workbench</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A new experiment from the default preset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export Everything…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write every plot (PNG, SVG, PDF) and the CSV files of the run into a folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S&amp;tep</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F10</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One iteration, then pause (for teaching)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>St&amp;op</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shift+F5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Compare Algorithms…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+K</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed: </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Full speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 iterations/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slow the run down for a demonstration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language (applies on restart)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About the workbench</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Bayesian Policy Search Workbench&lt;/b&gt; %1&lt;p&gt;Learns the gains of a controller by sampling them from a posterior with pseudo-marginal Metropolis–Hastings (a particle filter estimates J(θ) = E[exp(κR)]), beside REINFORCE, GPOMDP and eNAC.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load one of the thesis&apos; experiments or the default</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preset:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Experiment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>preset %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not open %1:
%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open experiment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save experiment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not save %1:
%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 — Bayesian Policy Search Workbench</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot start: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ready</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paused</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Finished</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Resume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 / %2 iterations · %3 it/s · %4 left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start learning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Experiment files (*.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Experiment files (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export everything to a folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The language will change when the workbench is restarted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>there is no run to export yet: start one first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resume the tuning session in a folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A folder for the tuning session&apos;s checkpoint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tuning session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a run is in progress: stop it first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the experiment is not valid: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no device connected: connect in the Hardware dock first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the session did not start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resumed from %1 after iteration %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tuning on the device; checkpoint in %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot start the tuning session: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paused for the operator: %1
(Resume in the tool bar continues the session.)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F&amp;igures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Thesis figures…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make any of the thesis&apos; figures from its presets, and export it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not made (drawings and photographs)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::workbench::ResultsView</name>
    <message>
        <source>Samples discarded as burn-in, as a share of the iterations so far. 75 % keeps the last quarter, the thesis&apos; point estimate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Traces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Histograms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Return</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Acceptance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time response</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Animation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Burn-in (traces and histograms):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Adaptation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Histograms per chain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One histogram line per chain instead of the pooled samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Diagnostics</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Autocorrelation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Acceptance rate of chain 1 (of %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 rows in all, burn-in up to iteration %2; computed in %3 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stages</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>record, %1 a stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A tempered SMC run has no burn-in: the histograms, the diagnostics and the posterior band are of the newest complete stage&apos;s population (at the end, the weighted posterior sample), and the traces shade the stages before it. The Stages tab shows every stage.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Burn-in: none for SMC (see the tooltip)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>population of stage %1 (β %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no complete stage yet</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::workbench::RunController</name>
    <message>
        <source>no experiment to run</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::workbench::ScriptedFigure</name>
    <message>
        <source>stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown figure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (Fig. %2): %3 rollouts…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 figure(s) made in %2, written to %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 figure(s) failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2% (%3 of %4 rollouts), %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>export to %1 failed: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: made in %2, wrote %3.png, .svg, .pdf, .csv</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>bps-workbench: error: %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bps::workbench::ScriptedRun</name>
    <message>
        <source>the run was stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>export to %1 failed: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>exported to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the run could not start</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
