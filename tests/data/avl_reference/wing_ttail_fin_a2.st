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

  Alpha =   2.00000     pb/2V =  -0.00000     p'b/2V =  -0.00000
  Beta  =   0.00000     qc/2V =   0.00000
  Mach  =     0.000     rb/2V =  -0.00000     r'b/2V =  -0.00000

  CXtot =   0.00618     Cltot =   0.00000     Cl'tot =   0.00000
  CYtot =   0.00000     Cmtot =  -0.17588
  CZtot =  -0.20979     Cntot =  -0.00000     Cn'tot =  -0.00000

  CLtot =   0.20988
  CDtot =   0.00115
  CDvis =   0.00000     CDind =   0.00115
  CLff  =   0.20984     CDff  =   0.00113    | Trefftz
  CYff  =   0.00000         e =    0.9286    | Plane  

   aileron         =   0.00000
   rudder          =   0.00000
   elevator        =   0.00000

 ---------------------------------------------------------------

 Stability-axis derivatives...

                             alpha                beta
                  ----------------    ----------------
 z' force CL |    CLa =   6.010100    CLb =  -0.000000
 y  force CY |    CYa =   0.000000    CYb =  -0.401877
 x' mom.  Cl'|    Cla =   0.000000    Clb =  -0.121705
 y  mom.  Cm |    Cma =  -5.097631    Cmb =  -0.000000
 z' mom.  Cn'|    Cna =  -0.000000    Cnb =   0.130708

                     roll rate  p'      pitch rate  q'        yaw rate  r'
                  ----------------    ----------------    ----------------
 z' force CL |    CLp =  -0.000000    CLq =  17.689599    CLr =   0.000000
 y  force CY |    CYp =  -0.121963    CYq =   0.000000    CYr =   0.313260
 x' mom.  Cl'|    Clp =  -0.606232    Clq =   0.000000    Clr =   0.087491
 y  mom.  Cm |    Cmp =   0.000000    Cmq = -48.729788    Cmr =   0.000000
 z' mom.  Cn'|    Cnp =  -0.007291    Cnq =  -0.000000    Cnr =  -0.104935

                  aileron      d1     rudder       d2     elevator     d3 
                  ----------------    ----------------    ----------------
 z' force CL |   CLd1 =   0.000000   CLd2 =   0.000000   CLd3 =   0.011521
 y  force CY |   CYd1 =  -0.000774   CYd2 =  -0.004707   CYd3 =   0.000000
 x' mom.  Cl'|   Cld1 =  -0.004857   Cld2 =  -0.000512   Cld3 =   0.000000
 y  mom.  Cm |   Cmd1 =  -0.000000   Cmd2 =  -0.000000   Cmd3 =  -0.054328
 z' mom.  Cn'|   Cnd1 =  -0.000046   Cnd2 =   0.001697   Cnd3 =  -0.000000
 Trefftz drag| CDffd1 =  -0.000000 CDffd2 =   0.000000 CDffd3 =   0.000200
 span eff.   |    ed1 =   0.000000    ed2 =  -0.000000    ed3 =  -0.062509



 Neutral point  Xnp =   1.241350

 Clb Cnr / Clr Cnb  =   1.116762    (  > 1 if spirally stable )
