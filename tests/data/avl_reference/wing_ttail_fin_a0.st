 ---------------------------------------------------------------
 Vortex Lattice Output -- Total Forces

 Configuration: wing_ttail_fin: swept dihedral wing, vertical fin, T-tail   
     # Surfaces =   5
     # Strips   = 160
     # Vortices =4800

  Sref =  10.800       Cref = 0.93300       Bref =  12.000    
  Xref = 0.45000       Yref =  0.0000       Zref =  0.0000    

 Standard axis orientation,  X fwd, Z down         

 Run case:  -unnamed-                              

  Alpha =   0.00000     pb/2V =  -0.00000     p'b/2V =  -0.00000
  Beta  =   0.00000     qc/2V =   0.00000
  Mach  =     0.000     rb/2V =  -0.00000     r'b/2V =  -0.00000

  CXtot =  -0.00000     Cltot =  -0.00000     Cl'tot =  -0.00000
  CYtot =   0.00000     Cmtot =   0.00000
  CZtot =  -0.00000     Cntot =  -0.00000     Cn'tot =  -0.00000

  CLtot =   0.00000
  CDtot =   0.00000
  CDvis =   0.00000     CDind =   0.00000
  CLff  =   0.00000     CDff  =   0.00000    | Trefftz
  CYff  =   0.00000         e =    0.0000    | Plane  

   aileron         =   0.00000
   rudder          =   0.00000
   elevator        =   0.00000

 ---------------------------------------------------------------

 Stability-axis derivatives...

                             alpha                beta
                  ----------------    ----------------
 z' force CL |    CLa =   6.012693    CLb =  -0.000000
 y  force CY |    CYa =   0.000000    CYb =  -0.407987
 x' mom.  Cl'|    Cla =   0.000000    Clb =  -0.113189
 y  mom.  Cm |    Cma =  -4.975568    Cmb =  -0.000000
 z' mom.  Cn'|    Cna =  -0.000000    Cnb =   0.133136

                     roll rate  p'      pitch rate  q'        yaw rate  r'
                  ----------------    ----------------    ----------------
 z' force CL |    CLp =  -0.000000    CLq =  17.853488    CLr =  -0.000000
 y  force CY |    CYp =  -0.167144    CYq =   0.000000    CYr =   0.307733
 x' mom.  Cl'|    Clp =  -0.609312    Clq =   0.000000    Clr =   0.044311
 y  mom.  Cm |    Cmp =   0.000000    Cmq = -48.383931    Cmr =  -0.000000
 z' mom.  Cn'|    Cnp =   0.015275    Cnq =  -0.000000    Cnr =  -0.104840

                  aileron      d1     rudder       d2     elevator     d3 
                  ----------------    ----------------    ----------------
 z' force CL |   CLd1 =  -0.000000   CLd2 =   0.000000   CLd3 =   0.011527
 y  force CY |   CYd1 =  -0.000779   CYd2 =  -0.004798   CYd3 =   0.000000
 x' mom.  Cl'|   Cld1 =  -0.004866   Cld2 =  -0.000528   Cld3 =   0.000000
 y  mom.  Cm |   Cmd1 =   0.000000   Cmd2 =  -0.000000   Cmd3 =  -0.054130
 z' mom.  Cn'|   Cnd1 =   0.000014   Cnd2 =   0.001732   Cnd3 =  -0.000000
 Trefftz drag| CDffd1 =   0.000000 CDffd2 =   0.000000 CDffd3 =   0.000000
 span eff.   |    ed1 =   0.000000    ed2 =   0.000000    ed3 =   0.000000



 Neutral point  Xnp =   1.222068

 Clb Cnr / Clr Cnb  =   2.011502    (  > 1 if spirally stable )
